// Restart bit-identity (docs/reliability.md): for the lattice, beam, contact
// and model scenes of the repository, shrunk to a few seconds, a run restarted
// from a checkpoint in its middle writes exactly the files of the run that
// never stopped: the same CSV rows (no gap, no duplicate), the same VTK frames
// and .pvd index, byte for byte. A run stopped early (its final rows and
// frame written after the checkpoint) and restarted from its last checkpoint
// must end the same way: the restart cuts those extra rows and frames away.

#include "run_files.hpp"
#include "scene_cases.hpp"

using namespace fracdem::test;

namespace {

using Case = SceneCase;

class Restart : public ::testing::TestWithParam<Case> {};

std::vector<std::string> args_of(const Case& c, const fs::path& out, const std::vector<std::string>& more = {}) {
  std::vector<std::string> a = {source_dir() + "/scenes/" + c.scene, "--out", out.string(), "--quiet"};
  for (const auto& s : c.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--set", "checkpoint.every=" + std::to_string(c.every), "--set", "checkpoint.keep=1000"});
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST_P(Restart, FromTheMiddleWritesTheFilesOfTheUninterruptedRun) {
  const Case& c = GetParam();
  const fs::path root = fs::temp_directory_path() / ("fracdem_restart_" + std::string(c.name) + "_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path a = root / "A", b = root / "B", e = root / "E";
  std::string out;
  ASSERT_EQ(fracdem_run(args_of(c, a), &out), 0) << out;
  const auto cks = checkpoints_of(a);
  ASSERT_GE(cks.size(), 2u) << c.name << ": the run wrote too few checkpoints";

  // B: a copy of A restarted from its middle checkpoint.
  fs::copy(a, b, fs::copy_options::recursive);
  const fs::path middle = b / "checkpoints" / cks[cks.size() / 2].filename();
  ASSERT_EQ(fracdem_run(args_of(c, b, {"--restart", middle.string()}), &out), 0) << out;
  expect_same_outputs(a, b, std::string(c.name) + " restarted at " + middle.filename().string());

  // E: stopped early (final outputs after its last checkpoint), then continued
  // with the original stop from the newest checkpoint of its folder.
  ASSERT_EQ(fracdem_run(args_of(c, e, {"--set", "stop.max_steps=" + std::to_string(c.stop_early)}), &out), 0) << out;
  ASSERT_FALSE(checkpoints_of(e).empty());
  ASSERT_EQ(fracdem_run(args_of(c, e, {"--restart", (e / "checkpoints").string()}), &out), 0) << out;
  expect_same_outputs(a, e, std::string(c.name) + " stopped at step " + std::to_string(c.stop_early) + " and continued");
  if (!HasFailure()) fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Restart, ::testing::ValuesIn(kSceneCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
