// A scene asking for more than the machine has fails before its model is
// generated, with the estimate (docs/reliability.md): no allocation of a
// model that cannot fit, no out-of-memory kill halfway through a run.

#include <chrono>

#include "harness.hpp"

using namespace fracdem::test;

namespace {

std::string check(const std::string& env, const std::string& sets, int& status) {
  return run_command(env + " " + fracdem_binary() + " check " + source_dir() + "/scenes/lattice_tension.yaml " + sets,
                     status);
}

TEST(Resources, AModelBeyondTheMemoryLimitIsRefusedWithItsEstimate) {
  int status;
  const std::string out = check("FRACDEM_MEMORY_LIMIT=5M", "", status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("lattice_tension.yaml:8:3: error: model: the scene asks for about 20000 particles and 60000 "
                     "bonds, an estimated 18.9 MiB of memory; FRACDEM_MEMORY_LIMIT leaves 5 MiB"),
            std::string::npos) << out;
  EXPECT_NE(out.find("nothing was run"), std::string::npos) << out;
  // The same scene fits the machine.
  const std::string ok = check("", "", status);
  EXPECT_EQ(status, 0) << ok;
}

TEST(Resources, AModelBeyondThirtyTwoBitIndicesIsRefusedAtOnce) {
  int status;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string out = check("", "--set model.nx=1000000 --set model.ny=100000", status);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("the scene asks for about 1e+11 particles and 3e+11 bonds; fracdem indexes particles and bond "
                     "ends with 32 bits"), std::string::npos) << out;
  // Refused from the parameters: 1e11 particles were never allocated (that
  // would take hours or die); any machine answers well within this bound.
  EXPECT_LT(seconds, 30.0);
}

TEST(Resources, TheMachinesMemoryBoundsARunTooLargeForIt) {
  int status;
  // 4e8 particles: below the index limit, far above any test machine's memory.
  const std::string out = check("", "--set model.nx=20000 --set model.ny=20000", status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("an estimated 369 GiB of memory;"), std::string::npos) << out;
  EXPECT_TRUE(out.find("MemAvailable leaves") != std::string::npos ||
              out.find("memory.max leaves") != std::string::npos) << out;
}

}  // namespace
