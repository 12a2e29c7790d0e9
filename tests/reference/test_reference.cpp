// The reference-test harness's driver: one test suite per plugin family, one
// test per case file of tests/reference/<family>/. Each case is replayed
//   - plain (one thread), and compared with its reference within its tolerance;
//   - on two threads with the parallel grain at 1, so even a few dozen
//     particles split across the team, and compared bit for bit with the plain
//     replay (results must not depend on the thread count);
//   - cut in two by a checkpoint (dynamics families): half the steps, a
//     checkpoint, a fresh build restored from it, the other half; bit for bit
//     the plain replay's final frame.
// FRACDEM_REFERENCE_GENERATE=1 (scripts/reference-generate) writes the
// references instead. A last test checks that every plugin the build ships has
// a case. How to add a case: docs/writing-plugins.md, "Reference tests".
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "harness.hpp"
#include "fracdem/families.hpp"
#include "plugin_catalog.hpp"
#include "reference_replay.hpp"

namespace fracdem::reference {
namespace {

using Replay = std::vector<Frame> (*)(const Case&, int);

// Which replay records what a family's plugins decide (the family table's `produces`).
Replay replay_of(const std::string& family) {
  const FamilyInfo* f = find_family(family);
  if (!f) throw std::runtime_error("no family '" + family + "' in the family table");
  switch (f->produces) {
    case Produces::model: return replay_generator;
    case Produces::files: return replay_output;
    case Produces::dynamics: break;
  }
  return replay_dynamics;
}

class ReferenceCase : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(ReferenceCase, ReplaysPlainOnTwoThreadsAndRestarted) {
  const Case c = load_case(GetParam());
  // The case must exercise the plugin it is about.
  ASSERT_NE(c.scene.find("type: " + c.plugin), std::string::npos)
      << c.path.string() << ": the scene does not use '" << c.plugin << "'";
  const Replay replay = replay_of(c.family);
  const auto plain = replay(c, 1);
  check_or_generate(c, plain);
  expect_identical(plain, replay(c, 2), c.name + ": one thread against two");
  // After a checkpoint: the dynamics families, whose state evolves.
  if (replay == replay_dynamics && c.steps >= 2) {
    const auto restarted = replay_dynamics_restarted(c);
    expect_identical({plain.back()}, restarted, c.name + ": plain against restarted from a checkpoint at step " +
                                                   std::to_string(c.steps / 2));
  }
}

std::string test_name(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string n = info.param.stem().string();
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

#define FRACDEM_REFERENCE_FAMILY(FAMILY)                                                              \
  INSTANTIATE_TEST_SUITE_P(FAMILY, ReferenceCase, ::testing::ValuesIn(case_files(#FAMILY)), test_name)

FRACDEM_REFERENCE_FAMILY(bond);
FRACDEM_REFERENCE_FAMILY(contact);
FRACDEM_REFERENCE_FAMILY(wall);
FRACDEM_REFERENCE_FAMILY(fracture);
FRACDEM_REFERENCE_FAMILY(integrator);
FRACDEM_REFERENCE_FAMILY(loading);
FRACDEM_REFERENCE_FAMILY(damping);
FRACDEM_REFERENCE_FAMILY(analysis);
FRACDEM_REFERENCE_FAMILY(generator);
FRACDEM_REFERENCE_FAMILY(output);

// Every plugin of the build (plugins/ and the kernel's built-ins) has a case,
// and no case folder is of a family the driver does not replay.
TEST(ReferenceCoverage, EveryShippedPluginHasACase) {
  PluginCatalog catalog;
  std::vector<std::string> errors;
  const auto all = catalog.load_all(errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  std::set<std::pair<std::string, std::string>> covered;
  for (const FamilyInfo& f : families())
    for (const auto& p : case_files(f.name)) covered.insert({f.name, load_case(p).plugin});
  int checked = 0;
  for (const PluginInfo* info : all) {
    ++checked;
    EXPECT_TRUE(covered.count({info->family(), info->name()}))
        << info->family() << " plugin '" << info->name() << "' (" << info->library
        << ") has no case in tests/reference/" << info->family() << "/";
  }
  EXPECT_GT(checked, 20);  // the catalog did find the build's plugins
  for (const auto& e : std::filesystem::directory_iterator(reference_dir())) {
    if (!e.is_directory()) continue;
    EXPECT_NO_THROW(replay_of(e.path().filename().string())) << e.path().string();
  }
}

}  // namespace
}  // namespace fracdem::reference
