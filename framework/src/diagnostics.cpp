#include "diagnostics.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace fracdem {

std::string printable_message(const std::string& text, std::size_t limit) {
  std::string out;
  const bool cut = text.size() > limit;
  const std::size_t head = cut ? limit * 3 / 4 : text.size(), tail = cut ? limit / 4 : 0;
  auto put = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k) {
      const unsigned char c = static_cast<unsigned char>(text[k]);
      if (c < 0x20 || c == 0x7f) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", c);
        out += buf;
      } else {
        out += static_cast<char>(c);
      }
    }
  };
  put(0, head);
  if (cut) {
    out += " … (" + std::to_string(text.size() - head - tail) + " characters cut) … ";
    put(text.size() - tail, text.size());
  }
  return out;
}

std::string Diagnostic::format() const {
  std::string s = where.file;
  // Appended piece by piece: ":" + std::to_string(...) trips GCC 12's -Wrestrict false positive.
  if (where.line > 0) {
    s += ':';
    s += std::to_string(where.line);
    s += ':';
    s += std::to_string(where.column);
  }
  s += ": error: ";
  if (!path.empty()) s += path + ": ";
  return s + message;
}

std::string Diagnostics::format() const {
  std::string s;
  for (auto& d : items_) s += d.format() + "\n";
  return s;
}

static std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  // Accept up to a third of the word's length in edits (at least 2): catches
  // typos without proposing unrelated names.
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string();
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (std::size_t k = 0; k < items.size(); ++k) s += (k ? sep : "") + items[k];
  return s;
}

}  // namespace fracdem
