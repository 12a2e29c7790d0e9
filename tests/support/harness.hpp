#pragma once
// Builds a Simulation from scene text for tests: the same loader, validation
// and plugin libraries a user's run goes through.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "scene.hpp"
#include "simulation.hpp"

namespace fracdem::test {

struct Built {
  std::unique_ptr<PluginCatalog> catalog;
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulation> sim;
  World& world() { return sim->world(); }
};

inline Built build(const std::string& text, const SceneOptions& opts = {}) {
  Built b;
  b.catalog = std::make_unique<PluginCatalog>();
  Diagnostics diag;
  b.scene = std::make_unique<Scene>(load_scene_text(text, "test-scene", opts, *b.catalog, diag));
  if (!diag.empty()) throw std::runtime_error("scene does not validate:\n" + diag.format() + "\n" + text);
  b.sim = std::make_unique<Simulation>(*b.scene, *b.catalog);
  return b;
}

// A triangular lattice scene with central springs; the caller adds the rest.
inline std::string lattice(int nx, int ny, double k = 1.0, double density = 1.9245) {
  return "fracdem: 1\nseed: 7\n"
         "model: {type: triangular_lattice, nx: " + std::to_string(nx) + ", ny: " + std::to_string(ny) +
         ", spacing: 1.0, fibre_fraction: 0.6, density: " + std::to_string(density) + "}\n"
         "bonds: [{type: central_spring, k: " + std::to_string(k) + "}]\n";
}

inline std::string run_command(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) { status = -1; return out; }
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

inline std::string fracdem_binary() { return std::string(FRACDEM_BINARY_DIR) + "/bin/fracdem"; }
inline std::string source_dir() { return FRACDEM_SOURCE_DIR; }

}  // namespace fracdem::test
