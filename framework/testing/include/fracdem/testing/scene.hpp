#pragma once
// Scenes and sessions for tests, through the public driver API
// (fracdem/session.hpp): the same loader, schemas and plugin libraries a
// `fracdem run` uses. A plugin under test is found like any plugin: on
// FRACDEM_PLUGIN_PATH (fracdem_add_plugin_test() sets it), or through the
// scene's `plugin_path:`.
//
//   auto s = fracdem::testing::prepared(fracdem::testing::lattice_scene(4, 3,
//       "bonds: [{type: my_law, k: 1.0}]\n"
//       "integrator: {type: velocity_verlet, dt: 0.05}\n"));
//   s.step(10);
//   EXPECT_NEAR(s.observable("potential_energy"), 0.0, 1e-12);

#include <cstdint>
#include <string>

#include "fracdem/session.hpp"

namespace fracdem::testing {

// The scene text checked against every plugin's schema; a scene that does not
// validate throws SceneError whose message lists every error with its line.
CheckedScene load(const std::string& scene_text, const LoadOptions& opts = {});
// A session of the scene: the world built, every plugin created and init()ed.
Session session(const std::string& scene_text, const LoadOptions& opts = {});
// The same, prepared: boundary conditions at t = 0, initial forces; ready to step().
Session prepared(const std::string& scene_text, const LoadOptions& opts = {});

// "fracdem: 1", `seed`, a triangular lattice of nx × ny fibres (spacing 1,
// fibre fraction 0.6, fibre mass 1, bond family `lattice`), then `blocks`
// (bonds, integrator, loading, ... as YAML text, each block on its own lines)
// and, unless `blocks` has one, `stop: {max_steps: 1000000}` (a scene needs a
// stop block; a test stepping by hand does not use it).
std::string lattice_scene(int nx, int ny, const std::string& blocks, std::uint64_t seed = 7);
// A number as scene text with every digit (%.17g; std::to_string keeps six decimals).
std::string num(double v);

// OpenMP threads for a scope: `threads` on the team and, with more than one,
// the parallel grain at 1 (fracdem::set_parallel_grain, what the environment
// variable FRACDEM_PARALLEL_GRAIN=1 does), so that even a few particles split
// across the team. One thread and the start grain come back at the end.
class Threads {
 public:
  explicit Threads(int threads);
  ~Threads();
  Threads(const Threads&) = delete;
  Threads& operator=(const Threads&) = delete;
};

// Moves every free component (one no loading prescribes) of a built session,
// before prepare(), by a uniform draw in [-a, a] (splitmix64 of `seed`: the
// same numbers on every machine), so that forces and torques are not zero.
struct Perturbation {
  unsigned long long seed = 1;
  double position = 0, rotation = 0, velocity = 0, angular_velocity = 0;
  bool any() const { return position != 0 || rotation != 0 || velocity != 0 || angular_velocity != 0; }
};
void perturb(Session& s, const Perturbation& p);

// A new empty folder under the system's temporary folder, removed with the object.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& label = "fracdem_testing");
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  void keep() { keep_ = true; }  // leave it for inspection (a failed check says where)

 private:
  std::string path_;
  bool keep_ = false;
};

}  // namespace fracdem::testing
