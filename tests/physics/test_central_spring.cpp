// Central spring, Wittel et al. Eq. 1 / docs/physics.md "Central spring": force law, rigid
// motions, Newton's third law.

#include <cmath>
#include <random>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::lattice;

namespace {
const std::string kStop = "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n";

// Rounding in l - l0 for O(1) coordinates is ~1e-16 l; forces are k times that.
constexpr double kRound = 1e-12;
}  // namespace

TEST(CentralSpring, ForceLawMatchesKTimesElongationAlongTheBond) {
  auto b = build(lattice(2, 1, 2.5) + kStop);  // one bond, l0 = 1, k = 2.5
  auto& P = b.world().particles;
  ASSERT_EQ(P.n, 2u);
  ASSERT_EQ(b.world().bonds[0].size(), 1u);
  const double l = 1.3, ang = 0.5236;  // stretched and turned
  P.x[1] = P.x[0] + l * std::cos(ang);
  P.y[1] = P.y[0] + l * std::sin(ang);
  b.sim->compute_forces();
  const double f = 2.5 * (l - 1.0);  // tension pulls i towards j
  EXPECT_NEAR(P.fx[0], f * std::cos(ang), 1e-14);
  EXPECT_NEAR(P.fy[0], f * std::sin(ang), 1e-14);
  EXPECT_NEAR(P.fx[1], -f * std::cos(ang), 1e-14);
  EXPECT_NEAR(P.fy[1], -f * std::sin(ang), 1e-14);
  EXPECT_NEAR(b.world().bonds[0].strain[0], 0.3, 1e-14);
  EXPECT_NEAR(b.world().bonds[0].axial_force[0], f, 1e-14);
  EXPECT_NEAR(b.sim->potential_energy(), 0.5 * 2.5 * 0.09, 1e-14);

  // Compression pushes apart.
  P.x[1] = P.x[0] + 0.8;
  P.y[1] = P.y[0];
  b.sim->compute_forces();
  EXPECT_NEAR(P.fx[0], -2.5 * 0.2, 1e-14);
  EXPECT_NEAR(P.fx[1], 2.5 * 0.2, 1e-14);
}

TEST(CentralSpring, RigidTranslationGivesZeroForce) {
  auto b = build(lattice(8, 6) + kStop);
  auto& P = b.world().particles;
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] += 3.7, P.y[p] -= 1.9;
  b.sim->compute_forces();
  for (std::size_t p = 0; p < P.n; ++p) {
    EXPECT_NEAR(P.fx[p], 0.0, kRound) << "particle " << p;
    EXPECT_NEAR(P.fy[p], 0.0, kRound) << "particle " << p;
  }
}

TEST(CentralSpring, RigidRotationsGiveZeroForceEvenAt90Degrees) {
  for (double deg : {90.0, 37.0, 180.0}) {
    auto b = build(lattice(8, 6) + kStop);
    auto& P = b.world().particles;
    const double a = deg * M_PI / 180, c = std::cos(a), s = std::sin(a);
    for (std::size_t p = 0; p < P.n; ++p) {
      const double x = P.x[p] - 2.0, y = P.y[p] - 1.0;
      P.x[p] = 2.0 + c * x - s * y;
      P.y[p] = 1.0 + s * x + c * y;
    }
    b.sim->compute_forces();
    double worst = 0;
    for (std::size_t p = 0; p < P.n; ++p) worst = std::max({worst, std::fabs(P.fx[p]), std::fabs(P.fy[p])});
    EXPECT_LT(worst, kRound) << "rotation by " << deg << " degrees";
  }
}

TEST(CentralSpring, NewtonsThirdLawForcesAndTorquesSumToZero) {
  auto b = build(lattice(10, 8, 3.0) + kStop);
  auto& P = b.world().particles;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] += u(rng), P.y[p] += u(rng);
  b.sim->compute_forces();
  double sx = 0, sy = 0, tz = 0, scale = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    sx += P.fx[p];
    sy += P.fy[p];
    tz += P.x[p] * P.fy[p] - P.y[p] * P.fx[p];  // central forces: no net torque
    scale += std::fabs(P.fx[p]) + std::fabs(P.fy[p]);
  }
  ASSERT_GT(scale, 1.0);  // the perturbation did load the springs
  EXPECT_NEAR(sx, 0.0, 1e-12 * scale);
  EXPECT_NEAR(sy, 0.0, 1e-12 * scale);
  EXPECT_NEAR(tz, 0.0, 1e-11 * scale);
}

TEST(CentralSpring, ForceIsMinusTheGradientOfTheEnergy) {
  auto b = build(lattice(5, 4, 2.0) + kStop);
  auto& P = b.world().particles;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] += u(rng), P.y[p] += u(rng);
  b.sim->compute_forces();
  const std::size_t q = 7;
  const double fx = P.fx[q], h = 1e-6;
  P.x[q] += h;
  const double ep = b.sim->potential_energy();
  P.x[q] -= 2 * h;
  const double em = b.sim->potential_energy();
  // Central difference: error O(h²) ~ 1e-12, rounding ~ 1e-16/h ~ 1e-10.
  EXPECT_NEAR(fx, -(ep - em) / (2 * h), 1e-8);
}
