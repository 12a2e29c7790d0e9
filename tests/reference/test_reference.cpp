// The reference-test harness's driver: one test suite per plugin family, one
// test per case file of tests/reference/<family>/. Each case is replayed by the
// test kit (fracdem::testing, framework/testing/: the same code a plugin
// author's tests use)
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

#include <filesystem>
#include <set>

#include "fracdem/families.hpp"
#include "fracdem/testing.hpp"
#include "plugin_catalog.hpp"

namespace fracdem::testing {
namespace {

std::string reference_dir() { return std::string(FRACDEM_SOURCE_DIR) + "/tests/reference"; }
std::vector<std::string> family_cases(const char* family) { return case_files(reference_dir() + "/" + family); }

class ReferenceCase : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceCase, ReplaysPlainOnTwoThreadsAndRestarted) { expect_reference_case(GetParam()); }

std::string test_name(const ::testing::TestParamInfo<std::string>& info) { return case_test_name(info.param); }

#define FRACDEM_REFERENCE_FAMILY(FAMILY) \
  INSTANTIATE_TEST_SUITE_P(FAMILY, ReferenceCase, ::testing::ValuesIn(family_cases(#FAMILY)), test_name)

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
    for (const auto& p : family_cases(f.name)) covered.insert({f.name, load_case(p).plugin});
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
    EXPECT_NE(find_family(e.path().filename().string()), nullptr) << e.path().string();
  }
}

}  // namespace
}  // namespace fracdem::testing
