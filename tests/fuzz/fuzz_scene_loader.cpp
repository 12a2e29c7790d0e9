// Fuzz target for the scene loader (docs/fuzzing.md): any bytes go through the
// loader the runner uses (load_scene_text with the build's plugin catalog) and,
// when the scene validates and the input is small, through building the
// Simulation (generator, plugins, pipeline). Errors reported through
// Diagnostics and std::exception (BuildError, PluginError, ...) are normal
// outcomes; a crash, a sanitizer report, an abort, a hang or an exception not
// derived from std::exception is a bug.
//
// Built two ways by tests/fuzz/CMakeLists.txt: with clang as a libFuzzer binary
// (FRACDEM_FUZZ=ON, scripts/fuzz), and with any compiler against replay_main.cpp,
// which feeds it the seed corpus and tests/fuzz/regressions/scene_loader/ in ctest.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "plugin_catalog.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace {

// Only inputs up to this size are built into a Simulation: a generator asked
// for a huge model is a resource-limit case, not what this target looks for,
// and small inputs keep the fuzzer fast. Larger ones are loaded and validated only.
constexpr std::size_t kMaxBuildBytes = 4096;

// Every plugin of the build's plugin folder, loaded once and kept loaded for
// the life of the process: libFuzzer keeps pointers into the coverage counters
// of each instrumented library it has seen, so none may be unloaded again.
fracdem::PluginCatalog& keep_plugins_loaded() {
  static fracdem::PluginCatalog* all = [] {
    auto* c = new fracdem::PluginCatalog();
    std::vector<std::string> errors;
    c->load_all(errors);
    return c;
  }();
  return *all;
}

// The catalog the loader sees. A scene's plugin_path appends folders to it;
// then it is replaced by a fresh one so that no input changes what the next
// one sees (the libraries stay loaded by keep_plugins_loaded()).
std::unique_ptr<fracdem::PluginCatalog>& catalog() {
  static std::unique_ptr<fracdem::PluginCatalog> c = std::make_unique<fracdem::PluginCatalog>();
  return c;
}

// FRACDEM_FUZZ_VERBOSE=1: one line per input on stderr, what became of it.
bool verbose() {
  static const bool v = std::getenv("FRACDEM_FUZZ_VERBOSE") != nullptr;
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  keep_plugins_loaded();
  auto& cat = catalog();
  const std::size_t dirs_before = cat->dirs().size();
  {
    const std::string text(reinterpret_cast<const char*>(data), size);
    fracdem::Diagnostics diag;
    try {
      const fracdem::Scene scene = fracdem::load_scene_text(text, "fuzz-scene", fracdem::SceneOptions{}, *cat, diag);
      if (!diag.empty()) {
        if (verbose()) std::fprintf(stderr, "fuzz: %zu scene errors, first: %s\n", diag.size(), diag.items()[0].format().c_str());
      } else if (size <= kMaxBuildBytes) {
        fracdem::Simulation sim(scene, *cat);
        if (verbose()) std::fprintf(stderr, "fuzz: built, %zu particles\n", sim.world().particles.n);
      } else if (verbose()) {
        std::fprintf(stderr, "fuzz: valid, not built (over %zu bytes)\n", kMaxBuildBytes);
      }
    } catch (const std::exception& e) {
      // A reported error: a normal outcome for hostile input.
      if (verbose()) std::fprintf(stderr, "fuzz: exception: %s\n", e.what());
    }
    (void)diag.format();  // the messages must be printable, whatever the input
  }
  if (cat->dirs().size() != dirs_before) cat = std::make_unique<fracdem::PluginCatalog>();
  return 0;
}
