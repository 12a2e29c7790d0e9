// docs/ stays true: the parameter reference is exactly what the plugin schemas
// say, and every scene under scenes/ passes `fracdem check`.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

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
  EXPECT_NE(out.find("bond/central_spring 1.2.0"), std::string::npos) << out;
  EXPECT_NE(out.find("  k: a number > 0 (N/m); optional"), std::string::npos) << out;
  EXPECT_NE(out.find("  E: a number > 0 (Pa); optional"), std::string::npos) << out;
  EXPECT_NE(out.find("(give exactly one of: k, E)"), std::string::npos) << out;
  const std::string unknown = run_command(fracdem_binary() + " plugins --describe nosuch", status);
  EXPECT_EQ(status, 1) << unknown;
}

// docs/reference/ holds exactly the pages `fracdem plugins --reference` writes:
// no page missing, none stale, none left over from a removed plugin.
TEST(Docs, PluginReferencePagesMatchThePluginSchemas) {
  const fs::path tmp = fs::temp_directory_path() / ("fracdem_reference_pages_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  int status;
  const std::string out = run_command(fracdem_binary() + " plugins --reference " + tmp.string(), status);
  ASSERT_EQ(status, 0) << out;
  auto files = [](const fs::path& root) {
    std::map<std::string, std::string> m;
    for (auto& e : fs::recursive_directory_iterator(root)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      m[fs::relative(e.path(), root).string()] = s.str();
    }
    return m;
  };
  const auto generated = files(tmp), committed = files(fs::path(source_dir()) / "docs" / "reference");
  fs::remove_all(tmp);
  EXPECT_GT(generated.size(), 30u);  // every plugin and kernel block has a page
  for (const auto& [path, text] : generated) {
    const auto c = committed.find(path);
    if (c == committed.end()) ADD_FAILURE() << "docs/reference/" << path << " is missing: run scripts/gen-docs";
    else EXPECT_TRUE(c->second == text) << "docs/reference/" << path << " is out of date: run scripts/gen-docs";
  }
  for (const auto& [path, text] : committed)
    if (!generated.count(path)) ADD_FAILURE() << "docs/reference/" << path << " belongs to no plugin: run scripts/gen-docs";
}
