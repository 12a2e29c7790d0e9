// Thread-count independence (docs/reliability.md): every scene of the test set,
// shrunk to seconds, run with --threads 1 and with --threads 2 writes the same
// files byte for byte: observables.csv, breaks.csv, the analyses' tables
// (cracks.csv and the like) and every VTK frame.
//
// The two-thread run gets FRACDEM_PARALLEL_GRAIN=1: at the default grain
// (4096) loops of these small scenes would stay on one thread and the test
// would compare a serial run with itself. The one-thread run keeps the default
// grain, so the comparison also covers the other half of the promise: the
// bits do not depend on where a loop is split either.

#include "run_files.hpp"
#include "scene_cases.hpp"

using namespace fracdem::test;

namespace {

struct ThreadCase {
  std::string name;
  std::string scene;  // under scenes/
  std::vector<std::string> sets;
};

std::vector<ThreadCase> cases() {
  std::vector<ThreadCase> out;
  // The restart set as it is, but the longest cases cut shorter: here every
  // case runs twice, one run of tiny loops on a team, beside other tests.
  for (const auto& c : kSceneCases) {
    ThreadCase t{c.name, c.scene, c.sets};
    const std::string n = c.name;
    if (n == "hpfrcc_tension_qs" || n == "wood_rt_qs") t.sets.push_back("stop.max_steps=8000");
    if (n == "hpfrcc_bending") t.sets.push_back("stop.max_time=0.0015");
    if (n == "disks_hertz") t.sets.push_back("stop.max_time=0.15");
    out.push_back(t);
  }
  // Scenes of scenes/ that the restart set does not hold, shrunk the same way,
  // with larger strain steps so that bonds break within the steps allowed.
  // wood_tr and wood_rt45: the wood model at other grain angles (other beam
  // orientations, peeling and wall breaks); transverse_ply: the full job (two
  // strain_rotation families, Hertz contact after the breaks, the crack table
  // cracks.csv) at 160 fibres; wood_constitutive: beams without fracture.
  const std::vector<std::string> small_wood = {"model.width=0.35e-3", "model.height=0.35e-3",
                                               "model.notch_depth=0.1e-3", "stop.max_steps=10000"};
  auto with = [](std::vector<std::string> v, const std::string& s) {
    v.push_back(s);
    return v;
  };
  out.push_back({"wood_tr_qs", "wood_tr.yaml", with(small_wood, "quasi_static.strain_step=1.0e-3")});
  out.push_back({"wood_rt45_qs", "wood_rt45.yaml", with(small_wood, "quasi_static.strain_step=2.0e-3")});
  out.push_back({"transverse_ply_full_qs", "transverse_ply.yaml",
                 {"model.nx=40", "model.ny=4", "quasi_static.strain_step=1.0e-3", "stop.max_steps=10000"}});
  out.push_back({"wood_constitutive_qs", "wood_constitutive.yaml",
                 {"model.width=0.3e-3", "model.height=0.3e-3", "stop.max_steps=6000"}});
  return out;
}

// gtest prints a parameter of a failed case: its name and arguments, not its bytes.
void PrintTo(const ThreadCase& c, std::ostream* os) {
  *os << c.name << " (" << c.scene;
  for (const auto& s : c.sets) *os << " --set " << s;
  *os << ")";
}

class Threads : public ::testing::TestWithParam<ThreadCase> {};

std::vector<std::string> args_of(const ThreadCase& c, const fs::path& out, int threads) {
  std::vector<std::string> a = {source_dir() + "/scenes/" + c.scene, "--out", out.string(), "--quiet",
                                "--threads", std::to_string(threads)};
  for (const auto& s : c.sets) a.insert(a.end(), {"--set", s});
  return a;
}

TEST_P(Threads, OneAndTwoThreadsWriteTheSameFiles) {
  const ThreadCase& c = GetParam();
  const fs::path root = fs::temp_directory_path() / ("fracdem_threads_" + c.name + "_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path one = root / "one", two = root / "two";
  std::string out;
  ASSERT_EQ(fracdem_run(args_of(c, one, 1), &out), 0) << out;
  // Passive waiting changes only how an idle thread waits at a barrier: with
  // ctest running tests side by side, spinning threads fight for the cores and
  // a run of tiny parallel loops takes many times longer.
  ASSERT_EQ(fracdem_run(args_of(c, two, 2), &out, {"FRACDEM_PARALLEL_GRAIN=1", "OMP_WAIT_POLICY=passive"}), 0)
      << out;
  // The runs must have done something worth comparing: several rows.
  const auto rows = read_csv((one / "observables.csv").string()).size();
  EXPECT_GE(rows, 3u) << c.name << ": too short a run to compare";
  expect_same_outputs(one, two, c.name + " on 1 and 2 threads");
  if (!HasFailure()) fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Threads, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<ThreadCase>& i) { return i.param.name; });

}  // namespace
