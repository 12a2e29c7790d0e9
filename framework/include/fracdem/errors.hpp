#pragma once
// What the public API throws (fracdem/session.hpp). Every message is complete
// as it stands: it names the scene file (or the name given to a scene built in
// code), the key path, what was expected and what was found.

#include <stdexcept>
#include <string>
#include <vector>

namespace fracdem {

// One error of a scene: where (file, 1-based line and column; 0 for a scene
// built in code or a --set override, which are located by `key` alone), the
// key path ("bonds[0].E") and what was expected and found.
struct SceneIssue {
  std::string file;
  int line = 0, column = 0;
  std::string key;
  std::string message;
  std::string text() const;  // "file:line:col: error: key: message"
};

// A scene that does not validate: every error at once, as the loader found
// them; what() is one line per error and a summary line.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, std::vector<SceneIssue> issues);
  const std::string& file() const { return file_; }
  const std::vector<SceneIssue>& issues() const { return issues_; }

 private:
  std::string file_;
  std::vector<SceneIssue> issues_;
};

// A scene that validates but cannot be built (a bond family no law takes, a
// plugin whose set-up refuses its group): located at the scene block.
class BuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that cannot go on (non-finite state, energy blow-up, runaway): names
// the step and the particle.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The API used out of order (stepping before prepare(), an unknown observable,
// outputs opened twice): a programming error of the caller, never a crash.
class SessionError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace fracdem
