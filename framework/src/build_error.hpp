#pragma once
// Errors of building a scene, located at the block that configured the part
// that failed: "file:line:col: error: path: message" (fracdem/errors.hpp's BuildError).

#include <exception>
#include <string>

#include "fracdem/errors.hpp"
#include "scene.hpp"

namespace fracdem {

[[noreturn]] inline void fail(const Block& b, const std::string& key, const std::string& msg) {
  throw BuildError(Diagnostic{b.where, b.path + key, msg}.format());
}

// Runs a plugin's set-up; its errors are reported at the block that configured it.
template <class F>
void located(const Block& b, F&& f) {
  try {
    f();
  } catch (const BuildError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    // Plugins name the key themselves ("loading[0].group: ..."); keep theirs.
    if (msg.rfind(b.path, 0) == 0) throw BuildError(Diagnostic{b.where, "", msg}.format());
    fail(b, "", msg);
  } catch (...) {
    fail(b, "", "plugin '" + b.type + "'" + (b.plugin && !b.plugin->library.empty() ? " from " + b.plugin->library : std::string()) +
                    " threw something that is not a std::exception; plugins must throw std::exception "
                    "(std::runtime_error with a message)");
  }
}

}  // namespace fracdem
