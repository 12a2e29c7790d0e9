// Rigid walls (issue 4): a disk resting on a half-plane under gravity has the
// Hertz static overlap and the wall carries its weight; an undamped bounce
// returns the speed; a segment is touched at its ends along the end normal.

#include <cmath>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

namespace {


constexpr double kE = 1.0e4, kNu = 0.3, kR = 0.5;
const double kEstar = kE / (1 - kNu * kNu);        // rigid wall

// One loose disk at the origin, mass 1 (square_lattice: node mass = density × spacing²).
std::string disk(const std::string& rest) {
  return "fracdem: 1\n"
         "model: {type: square_lattice, nx: 1, ny: 1, spacing: 1.0, radius: " + num(kR) + ", density: 1.0}\n" +
         rest + "stop: {max_steps: 1}\n";
}

}  // namespace

TEST(Walls, DiskRestsOnAHalfPlaneWithTheHertzOverlapAndTheWallCarriesItsWeight) {
  auto b = build(disk("walls: [{type: half_plane, point: [0, -0.5], normal: [0, 1], E: " + num(kE) +
                             ", nu: " + num(kNu) + ", gamma_n: 20}]\n"
                             "gravity: {g: [0, -9.81]}\n"
                             "integrator: {type: velocity_verlet, dt: 1e-4}\n"));
  auto& P = b.world().particles;
  ASSERT_EQ(P.n, 1u);
  ASSERT_DOUBLE_EQ(P.mass[0], 1.0);
  b.sim->prepare();
  for (int s = 0; s < 200000; ++s) b.sim->step();
  // Static balance m g = (4/3) E* √r δ^(3/2).
  const double delta = std::pow(9.81 / (4.0 / 3.0 * kEstar * std::sqrt(kR)), 2.0 / 3.0);
  const double overlap = kR - (P.y[0] - (-0.5));
  EXPECT_NEAR(overlap, delta, 1e-6 * delta);
  const fracdem::Vec2 f = b.sim->wall_force(0);
  EXPECT_NEAR(f.y, -9.81, 1e-6 * 9.81);  // the disk presses the wall down with its weight
  EXPECT_NEAR(f.x, 0.0, 1e-12);
  const auto obs = b.sim->observe();
  EXPECT_DOUBLE_EQ(obs.get("wall0_fy"), f.y);
}

TEST(Walls, UndampedBounceReturnsTheImpactSpeed) {
  auto b = build(disk("walls: [{type: half_plane, point: [0, -0.51], normal: [0, 1], E: " + num(kE) +
                             ", nu: " + num(kNu) + "}]\n"
                             "loading: [{type: initial_velocity, group: {all: true}, v: [0, -0.2]}]\n"
                             "integrator: {type: velocity_verlet, dt: 2e-5}\n"));
  auto& P = b.world().particles;
  b.sim->prepare();
  bool touched = false;
  for (int s = 0; s < 200000; ++s) {
    b.sim->step();
    touched |= b.sim->wall_force(0).y != 0.0;
    if (touched && b.sim->wall_force(0).y == 0.0) break;
  }
  ASSERT_TRUE(touched);
  EXPECT_NEAR(P.vy[0], 0.2, 1e-6 * 0.2);
  EXPECT_NEAR(P.vx[0], 0.0, 1e-15);
}

TEST(Walls, ASegmentIsTouchedAtItsEndAlongTheEndNormal) {
  // Segment from (1, 0) to (3, 0); the disk centre at (0.6, 0.3): the nearest point is the end (1, 0).
  auto b = build(disk("walls: [{type: segment, a: [1, 0], b: [3, 0], E: " + num(kE) + ", nu: " + num(kNu) +
                             "}]\nintegrator: {type: velocity_verlet, dt: 1e-4}\n"));
  auto& P = b.world().particles;
  P.x[0] = 0.6;
  P.y[0] = 0.3;
  b.sim->compute_forces();
  EXPECT_EQ(P.fx[0], 0.0);  // distance 0.5 = r: just touching, no force
  P.x[0] = 0.62;  // now 0.38, 0.3 from the end: dist 0.4841, overlap 0.0159
  b.sim->compute_forces();
  const double dd = kR - std::hypot(0.38, 0.3);
  const double f = 4.0 / 3.0 * kEstar * std::sqrt(kR) * std::pow(dd, 1.5);
  const double nx = -0.38 / std::hypot(0.38, 0.3), ny = 0.3 / std::hypot(0.38, 0.3);
  EXPECT_NEAR(P.fx[0], f * nx, 1e-12 * f);
  EXPECT_NEAR(P.fy[0], f * ny, 1e-12 * f);
}
