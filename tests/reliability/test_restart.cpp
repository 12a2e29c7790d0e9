// Restart bit-identity (docs/reliability.md): for the lattice, beam, contact
// and model scenes of the repository, shrunk to a few seconds, a run restarted
// from a checkpoint in its middle writes exactly the files of the run that
// never stopped: the same CSV rows (no gap, no duplicate), the same VTK frames
// and .pvd index, byte for byte. A run stopped early (its final rows and
// frame written after the checkpoint) and restarted from its last checkpoint
// must end the same way: the restart cuts those extra rows and frames away.

#include "run_files.hpp"

using namespace fracdem::test;

namespace {

struct Case {
  const char* name;
  const char* scene;  // under scenes/
  std::vector<std::string> sets;
  int every;          // checkpoint every (load) steps
  long stop_early;    // stop.max_steps of the run stopped early
};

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

// Small sizes: each case runs three times in a few seconds. stop_early falls
// between checkpoints, so the early run writes rows and a frame the restart removes.
const Case kCases[] = {
    {"lattice", "lattice_tension.yaml", {"model.nx=30", "model.ny=12", "loading[1].group.x_above=28.75", "stop.max_steps=1500"}, 200, 730},
    {"beam_lattice", "beam_lattice_tension.yaml", {"model.nx=20", "model.ny=8", "loading[1].group.x_above=18.5", "stop.max_steps=1500"}, 200, 730},
    {"beam_cantilever", "beam_cantilever.yaml", {"stop.max_steps=3000"}, 400, 1330},
    {"lattice_impact", "lattice_impact.yaml", {"model.nx=24", "model.ny=10", "stop.max_time=4"}, 50, 130},
    {"disks_hertz", "disks_settling.yaml", {"model.nx=15", "model.ny=10", "loading[1].group.x_above=0.15", "stop.max_time=0.3"}, 500, 1730},
    {"polygons", "polygons_settling.yaml", {"model.nx=8", "model.ny=6", "stop.max_time=0.1"}, 400, 1130},
    {"fiber_pullout", "fiber_pullout.yaml", {"stop.max_time=0.004"}, 800, 2130},
    {"hpfrcc_bending", "hpfrcc_bending.yaml", {"stop.max_time=0.003"}, 300, 1030},
    {"hpfrcc_tension_qs", "hpfrcc_tension.yaml", {"model.nx=30", "model.ny=10", "loading[1].group.x_above=26.0e-3", "stop.max_steps=16000"}, 1, 9500},
    {"transverse_ply_qs", "transverse_ply_small.yaml", {"model.nx=30", "model.ny=4", "stop.max_steps=6000"}, 5, 2500},
    {"wood_rt_qs", "wood_rt.yaml", {"model.width=0.35e-3", "model.height=0.35e-3", "model.notch_depth=0.1e-3",
                                    "stop.max_steps=20000"}, 1, 12500},
};

INSTANTIATE_TEST_SUITE_P(Scenes, Restart, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
