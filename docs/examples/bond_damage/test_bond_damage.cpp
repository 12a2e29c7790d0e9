// Tests of the bond-damage analysis with the installed test kit: its columns
// against the broken fraction and the strains counted by hand, a model without
// bonds refused, threads, restart and its reference case.
#include <algorithm>
#include <string>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

// A 12 x 6 spring lattice with Weibull strengths pulled apart until it breaks through.
const std::string kPulled = ft::lattice_scene(12, 6, R"(bonds: [{type: central_spring, k: 1.0}]
fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [-0.01, 0], dofs: x}
  - {type: velocity, group: {x_above: 10.75}, v: [0.01, 0], dofs: x}
damping: {type: viscous, gamma: 0.05}
analyses: [{type: bond_damage}]
output: [{type: csv, every: 10}]
)");

}  // namespace

TEST(BondDamage, IsTheBrokenFractionAndTheLargestIntactStrain) {
  fracdem::Session s = ft::prepared(kPulled);
  const fracdem::BondTable& t = s.bond_tables()[0];
  for (int k = 0; k < 40; ++k) {
    s.step(10);
    double largest = 0;
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) largest = std::max(largest, t.strain[b]);
    EXPECT_EQ(s.observable("bond_damage"), static_cast<double>(s.breaks().size()) / static_cast<double>(t.size()));
    EXPECT_EQ(s.observable("bond_max_strain"), largest);
  }
  EXPECT_GT(s.observable("bond_damage"), 0.0);  // the scene did break bonds
}

TEST(BondDamage, RefusesAModelWithoutBonds) {
  try {
    ft::session("fracdem: 1\n"
                "model: {type: random_disks, nx: 2, ny: 2, spacing: 1.0, r_min: 0.4, r_max: 0.5, density: 1.0}\n"
                "integrator: {type: velocity_verlet, dt: 0.01}\n"
                "analyses: [{type: bond_damage}]\n"
                "stop: {max_steps: 10}\n");
    ADD_FAILURE() << "a model without bonds was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("analyses[0]: no bonds to watch"), std::string::npos) << e.what();
  }
}

TEST(BondDamage, SameOnOneAndTwoThreads) { ft::expect_thread_independent(kPulled, 300); }
TEST(BondDamage, RestartFromACheckpointIsSeamless) { ft::expect_restart_identical(kPulled, 300, 150); }

FRACDEM_REFERENCE_CASES(BondDamageReference, FRACDEM_TEST_SOURCE_DIR "/reference");
