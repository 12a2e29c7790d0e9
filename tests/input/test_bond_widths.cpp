// Per-bond widths from the generator (GeneratedBond::width, BondTable::width):
// the wood walls and the random lattice's beams take their section from the
// model. Through a fixture generator (fixtures/width_chain.cpp): the laws use the
// widths, and a scene that gives a section twice, or none, or a model that gives
// widths to some bonds only, is refused with a message naming the block.

#include <cmath>
#include <string>

#include "harness.hpp"

using fracdem::test::build_error;

namespace {

std::string chain(const std::string& model_extra, const std::string& bond) {
  return "fracdem: 1\n"
         "plugin_path: " FIXTURE_DIR_C "\n"
         "model: {type: width_chain, n: 3" + model_extra + "}\n"
         "bonds: [" + bond + "]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\n"
         "stop: {max_steps: 1}\n";
}

// Axial force of bond b for a stretch of δ of particle 2 (and 1 for bond 0).
double axial_after_stretch(fracdem::test::Built& b, std::size_t bond, double delta) {
  auto& P = b.world().particles;
  P.x[2] += delta;
  if (bond == 0) P.x[1] += delta, P.x[2] -= delta;
  b.sim->compute_forces();
  return b.world().bonds[0].axial_force[bond];
}

}  // namespace

TEST(BondWidths, CentralSpringTakesEachBondsWidth) {
  // k_b = E h_b / l0 with h_b = 0.1 (b + 1): bond 1 is twice as stiff as bond 0.
  auto b = fracdem::test::build(chain(", width: 0.1", "{type: central_spring, E: 100.0}"));
  ASSERT_EQ(b.world().bonds[0].width.size(), 2u);
  EXPECT_NEAR(axial_after_stretch(b, 1, 1e-3), 100.0 * 0.2 * 1e-3, 1e-12);
  auto c = fracdem::test::build(chain(", width: 0.1", "{type: central_spring, E: 100.0}"));
  EXPECT_NEAR(axial_after_stretch(c, 0, 1e-3), 100.0 * 0.1 * 1e-3, 1e-12);
  // k overrides: it is a stiffness, not a material.
  auto k = fracdem::test::build(chain(", width: 0.1", "{type: central_spring, k: 3.0}"));
  EXPECT_NEAR(axial_after_stretch(k, 1, 1e-3), 3.0e-3, 1e-12);
}

TEST(BondWidths, TimoshenkoBeamTakesAreaAndInertiaFromTheWidth) {
  // A = h, I = h³/12 per bond: axial stiffness E h / l0 (bending follows the same h).
  auto b = fracdem::test::build(chain(", width: 0.1", "{type: timoshenko_beam, E: 100.0}"));
  EXPECT_NEAR(axial_after_stretch(b, 1, 1e-4), 100.0 * 0.2 * 1e-4, 1e-12);
  // Bending: turn particle 2 by φ; the moment at it is −k_b l0² (4 + Φ) φ with
  // k_b = E I / (l0³ (1 + Φ)), Φ = 12 E I / (G A l0²), G = E/2, h = 0.2.
  auto r = fracdem::test::build(chain(", width: 0.1", "{type: timoshenko_beam, E: 100.0}"));
  auto& P = r.world().particles;
  P.theta[2] += 1e-3;
  r.sim->compute_forces();
  const double h = 0.2, I = h * h * h / 12, phi = 12 * 100.0 * I / (50.0 * h);
  const double expected = -100.0 * I / (1 + phi) * (4 + phi) * 1e-3;
  EXPECT_NEAR(r.world().bonds[0].tj[1], expected, 1e-12 * std::fabs(expected));
}

TEST(BondWidths, SectionGivenTwiceNoneOrForSomeBondsIsRefused) {
  std::string e = build_error(chain(", width: 0.1", "{type: timoshenko_beam, E: 100.0, width: 0.3}"));
  EXPECT_NE(e.find("bonds[0]: the model gives every bond of this block its own width; drop width"), std::string::npos)
      << e;
  e = build_error(chain("", "{type: timoshenko_beam, E: 100.0}"));
  EXPECT_NE(e.find("bonds[0]: needs width, or A and I: the model gives these bonds no width"), std::string::npos) << e;
  e = build_error(chain("", "{type: central_spring, E: 100.0}"));
  EXPECT_NE(e.find("bonds[0]: E needs width: the model gives these bonds no width"), std::string::npos) << e;
  e = build_error(chain(", width: 0.1, mixed: true", "{type: central_spring, E: 100.0}"));
  EXPECT_NE(e.find("gave a width to some bonds of family 'walls' but not to others"), std::string::npos) << e;
  e = build_error(chain("", "{type: timoshenko_beam, E: 100.0, width: 0.1, A: 0.1, I: 1e-4}"));
  EXPECT_NE(e.find("give width or A and I, not both"), std::string::npos) << e;
}
