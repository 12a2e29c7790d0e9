// The pipeline holds only what the scene names: plugins that no block names are
// never loaded (not even mapped into the process), and stages without a plugin
// are absent.

#include <fstream>
#include <sstream>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::lattice;

namespace {

bool mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(library) != std::string::npos) return true;
  return false;
}

const std::string kRest =
    "integrator: {type: velocity_verlet, dt: 0.1}\n"
    "stop: {max_steps: 10}\n";

}  // namespace

TEST(Pipeline, PluginsTheSceneDoesNotNameAreNeverLoaded) {
  // This test binary links no VTK; the scene has no VTK output.
  ASSERT_FALSE(mapped("libvtkIOXML"));
  auto b = build(lattice(6, 4) + kRest + "output: [{type: csv, every: 5}]\n");
  EXPECT_TRUE(mapped("libfracdem_output_csv.so"));
  EXPECT_TRUE(mapped("libfracdem_bond_central_spring.so"));
  EXPECT_FALSE(mapped("libfracdem_output_vtk.so"));
  EXPECT_FALSE(mapped("libvtkIOXML"));
  EXPECT_FALSE(mapped("libfracdem_integrator_gear5.so"));
  EXPECT_FALSE(mapped("libfracdem_fracture_strain_rotation.so"));

  std::vector<std::string> names;
  for (auto& s : b.sim->stages()) names.push_back(s.name);
  // VI and VII are in every pipeline: the drivers run them between steps.
  EXPECT_EQ(names, (std::vector<std::string>{"II predictor", "III forces", "IV corrector", "VI updates", "VII observe"}));
  EXPECT_FALSE(b.world().particles.has_rotations);
  EXPECT_TRUE(b.world().particles.theta.empty());
  EXPECT_TRUE(b.world().bonds[0].phi_i.empty());
}

TEST(Pipeline, StagesAppearWhenTheirPluginsDo) {
  auto b = build(lattice(6, 4) + kRest +
                 "fracture: [{type: strain_rotation, eps_max: 0.1}]\n"
                 "loading: [{type: velocity, group: {x_below: 0.25}, v: [0, 0]}]\n"
                 "damping: {type: viscous, gamma: 0.1}\n");
  std::vector<std::string> names;
  for (auto& s : b.sim->stages()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"II predictor", "II.4 boundary conditions", "III forces",
                                             "IV corrector", "V fracture criterion", "VI updates", "VII observe"}));
  EXPECT_TRUE(mapped("libfracdem_fracture_strain_rotation.so"));
}

TEST(Pipeline, PrescribedComponentsFollowTheLoadingExactly) {
  // A clamped left column (x and y) and a right column pulled in x only.
  auto b = build(lattice(10, 6) + kRest +
                 "loading:\n"
                 "  - {type: velocity, group: {x_below: 0.25}, v: [0, 0]}\n"
                 "  - {type: velocity, group: {x_above: 8.75}, v: [0.01, 0], dofs: x}\n");
  auto& P = b.world().particles;
  for (int s = 0; s < 10; ++s) b.sim->step();
  const double t = b.world().time;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (P.x0[p] < 0.25) {
      EXPECT_EQ(P.x[p], P.x0[p]);
      EXPECT_EQ(P.y[p], P.y0[p]);
    } else if (P.x0[p] > 8.75) {
      EXPECT_DOUBLE_EQ(P.x[p], P.x0[p] + 0.01 * t);
      EXPECT_EQ(P.vx[p], 0.01);
    }
  }
  // The pulled column's y is free: the lattice contracts, so the top particle moves down.
  std::size_t top_right = P.n - 1;
  EXPECT_LT(P.y[top_right], P.y0[top_right]);
}

TEST(Pipeline, BuildErrorsNameTheBlockWithLineAndColumn) {
  const std::string text = lattice(6, 4) + kRest +
                           "loading:\n"
                           "  - {type: velocity, group: {x_above: 500}, v: [0, 0]}\n";
  try {
    build(text);
    FAIL() << "a group that selects nothing must be refused";
  } catch (const fracdem::BuildError& e) {
    // lattice() is 4 lines, kRest 2, "loading:" 1: the block starts at line 8, column 5.
    EXPECT_EQ(std::string(e.what()),
              "test-scene:8:5: error: loading[0].group: selects no particle; check the bounds against the model's "
              "extent");
  }
  try {
    std::string t = lattice(6, 4) + kRest;
    t.replace(t.find("k: 1.000000}"), 12, "k: 1, family: beams}");
    build(t);
    FAIL() << "an unknown bond family must be refused";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("error: bonds[0].family: the model makes no bond family 'beams'; it makes: lattice"),
              std::string::npos)
        << m;
  }
}

TEST(Pipeline, ARotationWithoutTInDofsIsAnError) {
  try {
    build(lattice(6, 4) + kRest + "loading: [{type: velocity, group: {x_below: 0.25}, v: [0, 0], omega: 1}]\n");
    FAIL() << "omega without t in dofs would be ignored silently";
  } catch (const fracdem::BuildError& e) {
    EXPECT_NE(std::string(e.what()).find("loading[0].omega: prescribes a rotation, but dofs 'xy' has no t"),
              std::string::npos)
        << e.what();
  }
}
