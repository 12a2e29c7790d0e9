#pragma once
// The two properties every plugin must have, checked on a scene that uses it:
//   - threads: the run is bit for bit the same on one thread and on two (with
//     the parallel grain at 1, so a small test scene really splits);
//   - restart: a run cut by a checkpoint and continued in a fresh session is
//     bit for bit the uninterrupted one (a plugin that keeps state in its
//     members and does not save() and restore() it fails here).
// Each compares the full state (snapshot(), fracdem/testing/frame.hpp) after
// every step, and, unless options.outputs is false, every file the scene's
// outputs and analyses write, byte for byte. The functions return the
// differences as text, empty when there are none; fracdem/testing.hpp has the
// GoogleTest forms expect_thread_independent() and expect_restart_identical().

#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/testing/frame.hpp"
#include "fracdem/testing/scene.hpp"

namespace fracdem::testing {

struct CheckOptions {
  LoadOptions load;      // --set and --seed for the scene
  Perturbation perturb;  // applied to each freshly built session before prepare()
  int threads = 2;       // the team compared with one thread
  // Open the scene's outputs (and the analyses' own files) into a temporary
  // folder, write them after every step as a run does, and compare the folders.
  bool outputs = true;
  // Keep the runs' folders when they differ, for a look (the message says
  // where); a test that expects the check to fail sets this false.
  bool keep_failed = true;
};

// The scene stepped `steps` times on one thread and on options.threads.
std::vector<std::string> thread_differences(const std::string& scene_text, std::int64_t steps,
                                            const CheckOptions& options = {});

// The scene stepped `steps` times in one session, and again with a checkpoint
// after `at_step` steps (written to a file and read back), restored into a
// fresh session that takes the remaining steps. The restored state must be the
// saved one, and every later step the uninterrupted run's.
std::vector<std::string> restart_differences(const std::string& scene_text, std::int64_t steps, std::int64_t at_step,
                                             const CheckOptions& options = {});

}  // namespace fracdem::testing
