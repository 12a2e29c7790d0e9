#pragma once
// Collects every error a scene has, so the user sees them all at once.

#include <string>
#include <vector>

namespace fracdem {

// Text from a scene as it may be shown on a terminal: control characters as
// \xNN (an escape sequence in a value must not recolour or clear the
// screen), and beyond `limit` bytes the middle cut out, saying how much.
std::string printable_message(const std::string& text, std::size_t limit = 2000);

struct Location {
  std::string file;  // scene file, or "--set" for a command-line override
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;
};

struct Diagnostic {
  Location where;
  std::string path;     // key path, e.g. bonds[0].E
  std::string message;  // what was expected and what was found
  std::string format() const;
};

class Diagnostics {
 public:
  // The message is made safe to print: control characters escaped, and a
  // message with a huge value echoed in it cut (printable_message).
  void error(Location where, std::string path, std::string message) {
    items_.push_back(Diagnostic{std::move(where), std::move(path), printable_message(message)});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::string format() const;  // one line per error, in the order found

 private:
  std::vector<Diagnostic> items_;
};


// Nearest candidate by edit distance, or "" when none is close enough.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& items, const std::string& sep = ", ");

}  // namespace fracdem
