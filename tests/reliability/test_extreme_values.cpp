// Derived quantities out of range are refused before the first step
// (docs/reliability.md "Extreme values"): a density of 1e308 used to make
// every mass infinite and the run end "completed" with NaN energies; masses
// of 1e-320, zero-length bonds and coincident particles passed `check` and the
// run then blamed the time step. Now the build names what came out wrong,
// where, and the block and the parameters that made it.

#include <gtest/gtest.h>

#include "harness.hpp"
#include "model_check.hpp"

using namespace fracdem;
using namespace fracdem::test;

namespace {

std::string lattice_scene(const std::string& density, const std::string& spacing = "1.0") {
  return "fracdem: 1\n"
         "model: {type: square_lattice, nx: 4, ny: 3, spacing: " + spacing + ", density: " + density + "}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\n"
         "stop: {max_steps: 10}\n";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ExtremeValues, AnInfiniteMassIsRefusedNamingTheDensity) {
  const std::string e = build_error(lattice_scene("1e308", "10.0"));  // mass = density × spacing² = 1e310
  EXPECT_TRUE(has(e, "test-scene:2:8: error: model: particle 0 has mass inf; it must be a positive, finite number"))
      << e;
  EXPECT_TRUE(has(e, "(density = 1e+308)")) << e;
}

TEST(ExtremeValues, ASubnormalMassIsRefused) {
  const std::string e = build_error(lattice_scene("1e-320"));
  EXPECT_TRUE(has(e, "model: particle 0 has mass 9.99989e-321; it must be a positive, finite number (not subnormal)"))
      << e;
  EXPECT_TRUE(has(e, "density = 9.99989e-321")) << e;
}

TEST(ExtremeValues, ATinySpacingIsRefusedNamingTheSpacing) {
  const std::string e = build_error(lattice_scene("1.0", "1e-200"));  // mass 1e-400: zero in doubles
  EXPECT_TRUE(has(e, "model: particle 0 has mass 0;")) << e;
  EXPECT_TRUE(has(e, "(spacing = 1e-200)")) << e;
}

TEST(ExtremeValues, AnOrdinaryModelPasses) { EXPECT_EQ(build_error(lattice_scene("1.0")), ""); }

TEST(ExtremeValues, CoincidentParticlesAndZeroLengthBondsAreRefused) {
  Built b = build(lattice_scene("1.0"));
  World w = b.world();
  w.particles.x[5] = w.particles.x[2];
  w.particles.y[5] = w.particles.y[2];
  try {
    check_model(*b.scene, w);
    FAIL() << "two particles at one place passed";
  } catch (const std::exception& e) {
    EXPECT_TRUE(has(e.what(), "particles 2 and 5 are both at (")) << e.what();
  }
  World z = b.world();
  z.bonds[0].rest_length[3] = 0.0;
  try {
    check_model(*b.scene, z);
    FAIL() << "a zero-length bond passed";
  } catch (const std::exception& e) {
    EXPECT_TRUE(has(e.what(), "bond 3 of bonds[0]")) << e.what();
    EXPECT_TRUE(has(e.what(), "has rest length 0")) << e.what();
  }
}

}  // namespace
