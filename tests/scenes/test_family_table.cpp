// The family table (fracdem/families.hpp) is the one list of plugin families:
// a scene with a block of every family must show each of them in the loaded
// scene, the resolved scene, `--dry-run`, run.json and the checkpoint. A copy
// of the list that drifts (a family missing from run.json, as analyses once
// were) fails here.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <set>

#include "fracdem/families.hpp"
#include "fracdem/session.hpp"
#include "harness.hpp"

namespace fs = std::filesystem;
using namespace fracdem;

namespace {

const std::string kScene = test::source_dir() + "/tests/scenes/every_family.yaml";

// The families of run.json's "plugins".
std::set<std::string> run_json_families(const std::string& json) {
  std::set<std::string> out;
  const nlohmann::json doc = nlohmann::json::parse(json);  // kept: at() refers into it
  for (const auto& p : doc.at("plugins")) out.insert(p.at("family").get<std::string>());
  return out;
}

TEST(FamilyTable, RowsAreInOrderAndNamedOnce) {
  std::set<std::string> names, keys;
  for (std::size_t k = 0; k < families().size(); ++k) {
    const FamilyInfo& f = families()[k];
    EXPECT_EQ(static_cast<std::size_t>(f.id), k);
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_TRUE(keys.insert(f.scene_key).second) << f.scene_key;
    EXPECT_EQ(find_family(f.name), &f);
    if (f.count == Multiplicity::exactly_one) {
      EXPECT_NE(f.missing_hint, nullptr) << f.name;
    }
  }
  EXPECT_EQ(find_family("no_such_family"), nullptr);
}

TEST(FamilyTable, EveryFamilyReachesLoaderDryRunRunJsonAndCheckpoint) {
  // The scene has a block of every family.
  const CheckedScene scene = CheckedScene::from_file(kScene);
  const std::string resolved = scene.resolved_yaml();
  for (const FamilyInfo& f : families())
    EXPECT_NE(resolved.find(std::string("\n") + f.scene_key + ":"), std::string::npos)
        << "the resolved scene has no '" << f.scene_key << "'";

  int status = 0;
  const std::string dry = test::run_command(test::fracdem_binary() + " run " + kScene + " --dry-run", status);
  ASSERT_EQ(status, 0) << dry;
  for (const FamilyInfo& f : families()) {
    const std::string line = std::string("  ") + f.name + " (" + f.scene_key + "): ";
    const auto at = dry.find(line);
    ASSERT_NE(at, std::string::npos) << "--dry-run lists no family " << f.name << ":\n" << dry;
    EXPECT_NE(dry.compare(at + line.size(), 4, "none"), 0) << "--dry-run lists no block of " << f.name;
  }

  const fs::path out = fs::path(testing::TempDir()) / "family_table_run";
  fs::remove_all(out);
  const std::string log = test::run_command(
      test::fracdem_binary() + " run " + kScene + " --quiet --out " + out.string() + " 2>&1", status);
  ASSERT_EQ(status, 0) << log;
  const auto in_json = run_json_families(test::read_file(out / "run.json"));
  for (const FamilyInfo& f : families())
    EXPECT_EQ(in_json.count(f.name), f.in_run_json ? 1u : 0u) << "run.json and family " << f.name;

  // The newest checkpoint: its plugin list names every family; the checkpointed
  // families' plugins are restored from it (a fresh session takes it).
  std::vector<fs::path> fdc;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) fdc.push_back(e.path());
  ASSERT_FALSE(fdc.empty());
  std::sort(fdc.begin(), fdc.end());
  const CheckpointFile file = read_checkpoint(fdc.back().string());
  const std::string listed = CheckpointReader(file.sections, file.path).text("meta/plugins");
  for (const FamilyInfo& f : families())
    EXPECT_NE(listed.find(std::string(" ") + f.name + "/"), std::string::npos)
        << "the checkpoint's plugin list has no " << f.name << ":\n" << listed;
  Session again(scene);
  EXPECT_NO_THROW(again.restore(file));
}

}  // namespace
