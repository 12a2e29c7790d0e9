// The public driver API (fracdem/session.hpp) from a caller's side: scenes
// from text and from a SceneValue tree load alike and fail alike (every error
// at once, located by key path when built in code); misuse is a clear
// exception; a session stepped by hand writes the same files as `fracdem run`;
// a checkpoint continues bit-identically and one of another scene is refused.
// Only public headers are included.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fracdem/session.hpp"

namespace fs = std::filesystem;
using fracdem::CheckedScene;
using fracdem::Session;
using V = fracdem::SceneValue;

namespace {

const char* kText = R"(fracdem: 1
seed: 3
model: {type: triangular_lattice, nx: 12, ny: 6, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}
bonds: [{type: central_spring, k: 1.0}]
fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [-2.0e-3, 0], dofs: x}
  - {type: velocity, group: {x_above: 11.25}, v: [2.0e-3, 0], dofs: x}
output: [{type: csv, every: 10}]
stop: {max_steps: 200}
)";

// The same scene as a tree built in code.
V scene_value() {
  return V::map({
      {"fracdem", 1},
      {"seed", 3},
      {"model", V::map({{"type", "triangular_lattice"}, {"nx", 12}, {"ny", 6}, {"spacing", 1.0},
                        {"fibre_fraction", 0.6}, {"density", 1.9245}})},
      {"bonds", V::list({V::map({{"type", "central_spring"}, {"k", 1.0}})})},
      {"fracture", V::list({V::map({{"type", "strain_rotation"},
                                    {"eps_max", V::map({{"weibull", V::map({{"scale", 0.02}, {"shape", 4}})}})}})})},
      {"integrator", V::map({{"type", "velocity_verlet"}, {"dt", 0.1}})},
      {"loading", V::list({V::map({{"type", "velocity"}, {"group", V::map({{"x_below", 0.25}})},
                                   {"v", V::list({-2.0e-3, 0})}, {"dofs", "x"}}),
                           V::map({{"type", "velocity"}, {"group", V::map({{"x_above", 11.25}})},
                                   {"v", V::list({2.0e-3, 0})}, {"dofs", "x"}})})},
      {"output", V::list({V::map({{"type", "csv"}, {"every", 10}})})},
      {"stop", V::map({{"max_steps", 200}})},
  });
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("session_api_" + name);
  fs::remove_all(d);
  return d;
}

TEST(SessionApi, SceneFromValueResolvesLikeTheSameText) {
  const CheckedScene a = CheckedScene::from_text(kText, "text");
  const CheckedScene b = CheckedScene::from_value(scene_value(), "value");
  EXPECT_EQ(a.resolved_yaml(), b.resolved_yaml());
  EXPECT_EQ(a.seed(), 3u);
  EXPECT_NE(a.resolved_yaml(99).find("seed: 99"), std::string::npos);
}

TEST(SessionApi, SceneValueErrorsComeTogetherLocatedByKeyPath) {
  V bad = scene_value();
  bad["bonds"] = V::list({V::map({{"type", "central_spring"}, {"kk", 1.0}})});
  bad["integrator"]["dt"] = "fast";
  bad["stpo"] = V::map({});
  try {
    (void)CheckedScene::from_value(bad, "built in code");
    FAIL() << "a bad scene loaded";
  } catch (const fracdem::SceneError& e) {
    ASSERT_EQ(e.issues().size(), 4u) << e.what();
    std::vector<std::string> keys;
    for (const auto& i : e.issues()) {
      EXPECT_EQ(i.file, "built in code");
      EXPECT_EQ(i.line, 0) << i.text();  // no lines in a tree built in code
      keys.push_back(i.key);
    }
    EXPECT_EQ(keys, (std::vector<std::string>{"stpo", "bonds[0].kk", "bonds[0]", "integrator.dt"}));
    EXPECT_NE(std::string(e.what()).find("built in code: error: integrator.dt: expected a number > 0"),
              std::string::npos)
        << e.what();
  }
}

TEST(SessionApi, MisuseIsAClearException) {
  Session s(CheckedScene::from_text(kText, "text"));
  EXPECT_THROW(s.step(), fracdem::SessionError);
  EXPECT_THROW(s.write_outputs(), fracdem::SessionError);
  s.prepare();
  s.step(3);
  EXPECT_EQ(s.step_count(), 3);
  try {
    (void)s.observable("no_such_thing");
    FAIL();
  } catch (const fracdem::SessionError& e) {
    EXPECT_NE(std::string(e.what()).find("no observable 'no_such_thing'; this session has: time, step"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)s.particle_column("theta"), fracdem::SessionError);  // springs: no rotations
  EXPECT_THROW((void)s.particle_column("z"), fracdem::SessionError);
  EXPECT_THROW(s.step(-1), fracdem::SessionError);
  // Restoring needs a fresh session.
  const auto file = fs::path(testing::TempDir()) / "session_api_misuse.fdc";
  s.write_checkpoint(file.string());
  EXPECT_THROW(s.restore(fracdem::read_checkpoint(file.string())), fracdem::SessionError);
}

TEST(SessionApi, ColumnsAreViewsOfTheKernelState) {
  Session s(CheckedScene::from_text(kText, "text"));
  s.prepare();
  const auto x = s.particle_column("x");
  EXPECT_EQ(x.data(), s.particles().x.data());  // no copy
  EXPECT_EQ(x.size(), s.particles().n);
  s.step(10);
  EXPECT_EQ(s.particle_column("x").data(), x.data());  // the same storage, stepped in place
  EXPECT_EQ(s.observable("step"), 10.0);
  EXPECT_EQ(s.bond_tables().size(), 1u);
}

TEST(SessionApi, CheckpointContinuesBitIdenticallyAndAnotherSceneIsRefused) {
  const CheckedScene scene = CheckedScene::from_text(kText, "text");
  Session a(scene);
  a.prepare();
  a.step(60);
  const auto file = (fs::path(testing::TempDir()) / "session_api.fdc").string();
  a.write_checkpoint(file);
  a.step(60);
  Session b(scene);
  b.restore(fracdem::read_checkpoint(file));
  EXPECT_TRUE(b.prepared());
  b.step(60);
  for (const auto& name : a.particle_column_names()) {
    const auto ca = a.particle_column(name), cb = b.particle_column(name);
    EXPECT_TRUE(std::equal(ca.begin(), ca.end(), cb.begin(), cb.end())) << name;
  }
  EXPECT_EQ(a.observable("potential_energy"), b.observable("potential_energy"));

  // A scene with another spring constant: refused with what differs.
  fracdem::LoadOptions stiffer;
  stiffer.set = {"bonds[0].k=2.0"};
  Session c(CheckedScene::from_text(kText, "text", stiffer));
  try {
    c.restore(fracdem::read_checkpoint(file));
    FAIL() << "a checkpoint of another scene was taken";
  } catch (const fracdem::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("bonds[0].k: 1 in the checkpoint, 2 now"), std::string::npos) << e.what();
  }
}

TEST(SessionApi, SteppedByHandWritesWhatTheRunWrites) {
  const CheckedScene scene = CheckedScene::from_text(kText, "text");
  const fs::path by_run = fresh_dir("run"), by_hand = fresh_dir("hand");
  {
    Session s(scene);
    fracdem::RunSettings rs;
    rs.out_dir = by_run.string();
    rs.quiet = true;
    ASSERT_EQ(s.run(rs).status, fracdem::RunStatus::Completed);
  }
  {
    Session s(scene);
    s.prepare();
    s.open_outputs(by_hand.string());
    s.write_outputs(true);
    for (int k = 0; k < 200; ++k) {
      s.step();
      s.write_outputs(false);
    }
    s.close_outputs();
  }
  EXPECT_EQ(slurp(by_hand / "observables.csv"), slurp(by_run / "observables.csv"));
  EXPECT_EQ(slurp(by_hand / "scene.resolved.yaml"), slurp(by_run / "scene.resolved.yaml"));
  EXPECT_NE(slurp(by_hand / "run.json").find("\"status\": \"completed\""), std::string::npos);
}

}  // namespace
