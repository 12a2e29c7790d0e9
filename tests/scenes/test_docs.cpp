// docs/ stays true: the parameter reference is exactly what the plugin schemas
// say, and every scene under scenes/ passes `fracdem check`.

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::fracdem_binary;
using fracdem::test::run_command;
using fracdem::test::source_dir;

TEST(Docs, ParameterReferenceMatchesThePluginSchemas) {
  int status;
  const std::string generated = run_command(fracdem_binary() + " plugins --markdown", status);
  ASSERT_EQ(status, 0) << generated;
  std::ifstream in(source_dir() + "/docs/parameters.md");
  std::ostringstream committed;
  committed << in.rdbuf();
  EXPECT_TRUE(generated == committed.str())
      << "docs/parameters.md is out of date: run scripts/gen-docs and commit the result";
}

TEST(Docs, EverySceneInTheRepositoryChecksClean) {
  int n = 0;
  for (auto& e : fs::directory_iterator(source_dir() + "/scenes")) {
    if (e.path().extension() != ".yaml") continue;
    int status;
    const std::string out = run_command(fracdem_binary() + " check " + e.path().string(), status);
    EXPECT_EQ(status, 0) << e.path() << "\n" << out;
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(Docs, DescribeListsEveryParameterWithUnitAndDefault) {
  int status;
  const std::string out = run_command(fracdem_binary() + " plugins --describe central_spring", status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("bond/central_spring 1.1.0"), std::string::npos) << out;
  EXPECT_NE(out.find("  k: a number > 0 (N/m); optional"), std::string::npos) << out;
  EXPECT_NE(out.find("  E: a number > 0 (Pa); optional"), std::string::npos) << out;
  EXPECT_NE(out.find("(give exactly one of: k, E)"), std::string::npos) << out;
  const std::string unknown = run_command(fracdem_binary() + " plugins --describe nosuch", status);
  EXPECT_EQ(status, 1) << unknown;
}
