// The test kit's own tests (fracdem/testing.hpp). A check that cannot fail is
// no check: each is shown passing on the kernel's plugins and failing on a
// fixture with the bug it is for (tests/kit/fixtures/, docs/examples/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}
std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

const std::string kFixtures = std::string("plugin_path: ") + KIT_FIXTURES + "\n";

// A 10 x 5 lattice of `bond` pulled apart, with the kernel's csv output unless `output` says otherwise.
std::string pulled(const std::string& bond, const std::string& extra = "",
                   const std::string& output = "output: [{type: csv, every: 10}]\n") {
  return ft::lattice_scene(10, 5, kFixtures + "bonds: [" + bond + R"(]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [-0.02, 0], dofs: x}
  - {type: velocity, group: {x_above: 8.75}, v: [0.02, 0], dofs: x}
damping: {type: viscous, gamma: 0.05}
)" + output + extra);
}
const std::string kSprings = pulled("{type: central_spring, k: 1.0}",
                                    "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}}]\n");
const std::string kSoftening = pulled("{type: softening_spring, k: 1.0, eps_peak: 0.01, eps_fail: 0.03}");
const std::string kForgetful = pulled("{type: softening_spring_without_checkpoint, k: 1.0, eps_peak: 0.01, eps_fail: 0.03}");

// For the checks that must fail: no folders left behind.
ft::CheckOptions discard() {
  ft::CheckOptions o;
  o.keep_failed = false;
  return o;
}

}  // namespace

// --- Scenes and sessions ------------------------------------------------------

TEST(KitScenes, BuildASessionFromSceneText) {
  fracdem::Session s = ft::prepared(ft::lattice_scene(4, 3, "bonds: [{type: central_spring, k: 1.0}]\n"
                                                            "integrator: {type: velocity_verlet, dt: 0.05}\n"));
  EXPECT_EQ(s.particles().n, 12u);
  EXPECT_TRUE(s.prepared());
  s.step(3);
  EXPECT_EQ(s.step_count(), 3);
  EXPECT_EQ(s.observable("potential_energy"), 0.0);  // a lattice at rest stays at rest
}

TEST(KitScenes, ASceneThatDoesNotValidateSaysWhere) {
  try {
    ft::load(ft::lattice_scene(4, 3, "bonds: [{type: central_spring, kk: 1.0}]\n"
                                     "integrator: {type: velocity_verlet, dt: 0.05}\n"));
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const fracdem::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("test scene:4:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("kk"), std::string::npos) << e.what();
  }
}

TEST(KitScenes, PerturbMovesOnlyFreeComponentsAndOnlyBeforePrepare) {
  fracdem::Session s = ft::session(pulled("{type: central_spring, k: 1.0}"));
  const auto x0 = std::vector<double>(s.particle_column("x").begin(), s.particle_column("x").end());
  ft::perturb(s, {.seed = 3, .position = 0.01});
  const auto x = s.particle_column("x"), imx = s.particle_column("inv_mass_x");
  int moved = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    if (imx[p] == 0) EXPECT_EQ(x[p], x0[p]) << "prescribed particle " << p << " moved";
    else moved += x[p] != x0[p];
  }
  EXPECT_GT(moved, 30);
  s.prepare();
  EXPECT_THROW(ft::perturb(s, {.position = 0.01}), fracdem::SessionError);
}

TEST(KitScenes, NumKeepsEveryDigit) { EXPECT_EQ(std::stod(ft::num(0.1 + 0.2)), 0.1 + 0.2); }

// --- Threads -----------------------------------------------------------------

TEST(KitThreads, PassesForTheKernelsPlugins) {
  const auto found = ft::thread_differences(kSprings, 120);
  EXPECT_TRUE(found.empty()) << joined(found);
}

TEST(KitThreads, CatchesAForceThatDependsOnTheThread) {
  const auto found = ft::thread_differences(pulled("{type: thread_dependent, k: 1.0}"), 20, discard());
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(mentions(found, "one thread against 2: step 0")) << joined(found);  // already the initial forces
  EXPECT_TRUE(mentions(found, "particles.fx[")) << joined(found);
  EXPECT_TRUE(mentions(found, "observables.csv differs")) << joined(found);
  EXPECT_FALSE(mentions(found, "kept in")) << joined(found);
}

TEST(KitThreads, AFailedCheckKeepsTheFoldersAndSaysWhere) {
  const auto found = ft::thread_differences(pulled("{type: thread_dependent, k: 1.0}"), 2);
  ASSERT_FALSE(found.empty());
  const std::string& last = found.back();
  const auto at = last.find("kept in ");
  ASSERT_NE(at, std::string::npos) << last;
  const std::string folder = last.substr(at + 8);
  EXPECT_TRUE(std::filesystem::exists(folder + "/1/observables.csv")) << folder;
  EXPECT_TRUE(std::filesystem::exists(folder + "/2/observables.csv")) << folder;
  std::filesystem::remove_all(folder);
}

// The GoogleTest form reports at the caller's line; failures_of() intercepts it.
TEST(KitThreads, ExpectFormReportsEachDifferenceAsAFailure) {
  const auto failures =
      ft::failures_of([] { ft::expect_thread_independent(pulled("{type: thread_dependent, k: 1.0}"), 5, discard()); });
  EXPECT_GT(failures.size(), 3u);
  EXPECT_TRUE(ft::failures_of([] { ft::expect_thread_independent(kSprings, 5); }).empty());
}

// --- Restarts ----------------------------------------------------------------

TEST(KitRestart, PassesForTheKernelsPlugins) {
  const auto found = ft::restart_differences(kSprings, 120, 60);
  EXPECT_TRUE(found.empty()) << joined(found);
}

TEST(KitRestart, PassesForTheSofteningSpringWithItsSaveAndRestore) {
  const auto found = ft::restart_differences(kSoftening, 160, 90);
  EXPECT_TRUE(found.empty()) << joined(found);
}

// docs/examples/softening_spring before it had save() and restore(): the
// restarted run forgets the damage. That shows once a spring unloads from
// beyond its peak (while the strain only rises, the forgotten largest strain is
// the current one): here by step 70. The states part from the first step after
// the restart on, and the csv rows with them.
TEST(KitRestart, CatchesALawThatDoesNotSaveItsHistory) {
  const auto found = ft::restart_differences(kForgetful, 160, 90, discard());
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(mentions(found, "uninterrupted against restarted at step 90: step 91.particles.")) << joined(found);
  EXPECT_TRUE(mentions(found, "observables.csv differs")) << joined(found);
}

TEST(KitRestart, CatchesAnOutputThatForgetsItsPlaceInItsFile) {
  const std::string scene = pulled("{type: central_spring, k: 1.0}", "", "output: [{type: forgetful_rows, every: 5}]\n");
  const auto found = ft::restart_differences(scene, 40, 20, discard());
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(mentions(found, "rows.txt differs from byte 0")) << joined(found);
  // The state itself continues: only the file is wrong.
  EXPECT_FALSE(mentions(found, "particles.")) << joined(found);
}

TEST(KitRestart, RefusesACheckpointStepOutsideTheRun) {
  EXPECT_TRUE(mentions(ft::restart_differences(kSprings, 10, 11), "not within the 10 steps"));
}

// --- Frames and folders ------------------------------------------------------

TEST(KitFrames, DifferencesAreBitForBit) {
  ft::Frame a{"f", {}}, b{"f", {}};
  a.add("v", {1.0, 0.0, std::nan("")});
  b.add("v", {1.0, -0.0, std::nan("")});
  EXPECT_TRUE(ft::differences({a}, {a}, "same").empty());
  const auto d = ft::differences({a}, {b}, "signed zero");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("f.v[1] = 0 against -0"), std::string::npos) << d[0];
  b.add("w", 2.0);
  EXPECT_TRUE(mentions(ft::differences({a}, {b}, "extra"), "column 'w' only on the second side"));
}

TEST(KitFrames, FolderDifferencesCompareBytesAndSkipRunJson) {
  ft::TemporaryFolder a, b;
  auto put = [](const std::string& path, const std::string& text) { std::ofstream(path) << text; };
  put(a / "x.csv", "1,2\n3,4\n"), put(b / "x.csv", "1,2\n3,5\n");
  put(a / "run.json", "{1}"), put(b / "run.json", "{2}");
  put(a / "only_a.txt", "");
  const auto d = ft::folder_differences(a.path(), b.path(), "runs");
  ASSERT_EQ(d.size(), 2u) << joined(d);
  EXPECT_TRUE(mentions(d, "x.csv differs from byte 6 (line 2")) << joined(d);
  EXPECT_TRUE(mentions(d, "only_a.txt is written only by the first run")) << joined(d);
}

// --- Reference cases ----------------------------------------------------------

const std::string kSpringCase = std::string(FRACDEM_SOURCE_DIR) + "/tests/reference/bond/central_spring.yaml";

TEST(KitReference, AKernelCasePasses) {
  const auto found = ft::check_case(kSpringCase);
  EXPECT_TRUE(found.empty()) << joined(found);
}

TEST(KitReference, AChangedValueIsReportedWithItsColumnAndTolerance) {
  ft::Case c = ft::load_case(kSpringCase);
  EXPECT_EQ(c.family, "bond");
  EXPECT_EQ(c.kind, ft::ReplayKind::dynamics);
  const auto plain = ft::replay(c, 1);
  EXPECT_TRUE(ft::reference_differences(c, plain).empty());
  auto changed = plain;
  changed[1].columns[3].values[2] *= 1 + 1e-6;  // "after": step, time, dt, x
  const auto d = ft::reference_differences(c, changed);
  ASSERT_EQ(d.size(), 1u) << joined(d);
  EXPECT_NE(d[0].find("central_spring after.x[2]"), std::string::npos) << d[0];
  EXPECT_NE(d[0].find("allowed"), std::string::npos) << d[0];
}

TEST(KitReference, ACaseWithoutReferenceSaysHowToWriteIt) {
  ft::Case c = ft::load_case(kSpringCase);
  c.reference.clear();
  EXPECT_TRUE(mentions(ft::reference_differences(c, {}), "FRACDEM_REFERENCE_GENERATE=1"));
}

// A case outside tests/reference/<family>/ takes its family from its plugin;
// write_reference() writes what load_case() reads back.
TEST(KitReference, WriteAndReadBackACaseOutsideTheKernelsFolders) {
  ft::TemporaryFolder dir;
  std::filesystem::copy_file(kSpringCase, dir / "mine.yaml");
  ft::Case c = ft::load_case(dir / "mine.yaml");
  EXPECT_EQ(c.family, "bond");
  const auto frames = ft::replay(c, 1);
  ft::write_reference(c, frames);
  const ft::Case back = ft::load_case(dir / "mine.yaml");
  EXPECT_EQ(back.head, c.head);
  EXPECT_TRUE(ft::reference_differences(back, frames).empty());
  EXPECT_TRUE(ft::differences(back.reference, frames, "written and read back").empty());
}

TEST(KitReference, CaseFilesFindsYamlInSubfoldersSorted) {
  const auto files = ft::case_files(std::string(FRACDEM_SOURCE_DIR) + "/tests/reference");
  ASSERT_GT(files.size(), 30u);
  EXPECT_TRUE(std::is_sorted(files.begin(), files.end()));
  EXPECT_EQ(ft::case_test_name("/a/b/gear5_adaptive.yaml"), "gear5_adaptive");
  EXPECT_TRUE(ft::case_files("/no/such/folder").empty());
}
