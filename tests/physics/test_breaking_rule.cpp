// Breaking rule of Wittel et al. Eq. 10 (docs/physics.md "Breaking rule") on a beam:
//   (ε⁺/ε_max)² + max(|φ_i|, |φ_j|)/θ_max ≥ 1.
// The boundary points (ε_max, 0) and (0, θ_max) break, points just inside do
// not, compression alone never breaks, and each break records its cause.
// Values are chosen exactly representable (0.25, 0.5, 0.125) so that the
// boundary is hit exactly in floating point.

#include <cmath>

#include "harness.hpp"

using fracdem::test::build;

namespace {

// One beam from (0,0) to (1,0) with constant thresholds ε_max = 0.25, θ_max = 0.5.
fracdem::test::Built one_beam() {
  return build(
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.1}]\n"
      "fracture: [{type: strain_rotation, eps_max: 0.25, theta_max: 0.5}]\n"
      "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
}

// Sets the beam to strain eps (along x) and end rotations (phi_i, phi_j), then checks.
struct Outcome {
  bool broke;
  fracdem::BreakCause cause;
};
Outcome load(double eps, double phi_i, double phi_j) {
  auto b = one_beam();
  auto& P = b.world().particles;
  P.x[1] = P.x0[1] + eps;  // l0 = 1
  P.theta[0] = phi_i;
  P.theta[1] = phi_j;
  b.sim->compute_forces();
  const auto& t = b.world().bonds[0];
  EXPECT_DOUBLE_EQ(t.strain[0], eps);
  EXPECT_DOUBLE_EQ(t.phi_i[0], phi_i);
  EXPECT_DOUBLE_EQ(t.phi_j[0], phi_j);
  const std::size_t n = b.sim->check_fracture();
  Outcome o{n == 1, fracdem::BreakCause::Other};
  if (o.broke) {
    o.cause = b.world().breaks.at(0).cause;
    EXPECT_EQ(t.broken[0], static_cast<std::uint8_t>(o.cause));
  }
  return o;
}

}  // namespace

TEST(BreakingRule, StrainBoundaryBreaksJustInsideDoesNot) {
  auto o = load(0.25, 0, 0);
  EXPECT_TRUE(o.broke);
  EXPECT_EQ(o.cause, fracdem::BreakCause::Strain);
  EXPECT_FALSE(load(0.25 * (1 - 1e-9), 0, 0).broke);
}

TEST(BreakingRule, RotationBoundaryBreaksJustInsideDoesNot) {
  auto o = load(0, 0, 0.5);
  EXPECT_TRUE(o.broke);
  EXPECT_EQ(o.cause, fracdem::BreakCause::Rotation);
  o = load(0, -0.5, 0);  // either end, either sign: max(|φ_i|, |φ_j|)
  EXPECT_TRUE(o.broke);
  EXPECT_EQ(o.cause, fracdem::BreakCause::Rotation);
  EXPECT_FALSE(load(0, 0.5 * (1 - 1e-9), -0.5 * (1 - 1e-9)).broke);
}

TEST(BreakingRule, CombinedTermsBreakTogetherOnTheCurve) {
  // ε = ε_max/2 gives 1/4; φ = 3/4 θ_max = 0.375 gives 3/4: exactly on the curve.
  auto o = load(0.125, 0.375, 0);
  EXPECT_TRUE(o.broke);
  EXPECT_EQ(o.cause, fracdem::BreakCause::Both);
  EXPECT_FALSE(load(0.125, 0.375 * (1 - 1e-9), 0).broke);
  // Neither term alone would break here.
  EXPECT_FALSE(load(0.125, 0, 0).broke);
  EXPECT_FALSE(load(0, 0.375, 0).broke);
}

TEST(BreakingRule, CompressionAloneNeverBreaks) {
  EXPECT_FALSE(load(-0.5, 0, 0).broke);
  // Compression does not add to the rotation term either: ε⁺ = 0.
  EXPECT_FALSE(load(-0.5, 0.49, 0).broke);
  EXPECT_TRUE(load(-0.5, 0.5, 0).broke);
}

TEST(BreakingRule, ABrokenBeamCarriesNothingFromTheNextEvaluation) {
  auto b = one_beam();
  auto& P = b.world().particles;
  P.x[1] = P.x0[1] + 0.3;
  P.theta[1] = 0.1;
  b.sim->compute_forces();
  ASSERT_GT(std::fabs(P.fx[0]), 0.0);
  ASSERT_EQ(b.sim->check_fracture(), 1u);
  b.sim->compute_forces();
  EXPECT_EQ(P.fx[0], 0.0);
  EXPECT_EQ(P.fy[0], 0.0);
  EXPECT_EQ(P.torque[0], 0.0);
  EXPECT_EQ(P.torque[1], 0.0);
  EXPECT_EQ(b.sim->potential_energy(), 0.0);
  EXPECT_EQ(b.sim->check_fracture(), 0u);  // broken once, recorded once
  EXPECT_EQ(b.world().breaks.size(), 1u);
}
