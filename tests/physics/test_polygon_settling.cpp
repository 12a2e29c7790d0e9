// Polygons under gravity (the checks of docs/physics.md "Overlapping polygons"):
// two squares stacked on a half-plane floor come to rest, with the static overlap
// areas that balance the weights (E A / L_c = m g between them, E A / (2 r_eq) on
// the floor) and the floor carrying both weights; a pile of jittered Voronoi
// polygons in a box of three half-planes comes to rest too. On an incline (tilted
// gravity) the tangential spring holds a block below the friction angle, where
// Wittel et al.'s viscous friction lets it creep at g sin α / γ_t, and above it the
// block slides with the Coulomb acceleration g (sin α − μ cos α), with and
// without the spring.

#include <cmath>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

namespace {

constexpr double kE = 1.0e4, kG = 9.81;

std::string stacked(double jitter, int nx, int ny, const std::string& walls) {
  return "fracdem: 1\nseed: 3\n"
         "model: {type: random_polygons, nx: " + std::to_string(nx) + ", ny: " + std::to_string(ny) +
         ", spacing: 1.0, density: 1.0, jitter: " + num(jitter) + ", shrink: 0.9}\n"
         "contacts: [{type: polygon_overlap, E: " + num(kE) + ", gamma_n: 100, mu: 0.5, gamma_t: 100, kt_ratio: 0.5}]\n"
         "walls:\n" + walls +
         "gravity: {g: [0, " + num(-kG) + "]}\n"
         // The contact damping acts on the relative velocity at the overlap
         // centroid, so a face resting on a face rocks about that point undamped
         // (docs/physics.md "Overlapping polygons"); a little background damping
         // settles that mode.
         "damping: {type: viscous, gamma: 2}\n"
         "integrator: {type: velocity_verlet, dt: 1e-3}\nstop: {max_steps: 100000}\n";
}

const std::string kFloor =
    "  - {type: half_plane, point: [0, 0], normal: [0, 1], E: " + num(kE) + ", nu: 0, gamma_n: 100, mu: 0.5, gamma_t: 100, kt_ratio: 0.5}\n";

}  // namespace

TEST(PolygonSettling, TwoStackedSquaresRestWithTheStaticOverlaps) {
  // jitter 0: the cells are the unit squares, shrunk to side 0.9.
  auto b = build(stacked(0.0, 1, 2, kFloor));
  auto& P = b.world().particles;
  ASSERT_EQ(P.n, 2u);
  const double m = 0.81, req = 0.9 / std::sqrt(M_PI);
  ASSERT_NEAR(P.mass[0], m, 1e-12);
  b.sim->prepare();
  for (int s = 0; s < 8000; ++s) b.sim->step();  // 8 s: the damping time of the rocking is 1/γ = 0.5 s
  EXPECT_LT(b.sim->kinetic_energy(), 1e-12);
  // Floor: E A_floor / (2 r_eq) = 2 m g; between the squares: E A / L_c = m g with L_c = r_eq.
  const fracdem::Vec2 f = b.sim->wall_force(0);
  EXPECT_NEAR(f.y, -2 * m * kG, 1e-6 * m * kG);
  // Sideways, the floor holds at most the push of a contact line tilted by δ/w
  // between the squares (see below): m g δ/w with δ = A/w.
  const double tilt = m * kG * req / kE / 0.9 / 0.9;
  EXPECT_LT(std::fabs(f.x), m * kG * tilt);
  const auto& C = b.world().contacts;
  ASSERT_EQ(C.size(), 1u);
  EXPECT_NEAR(C.overlap[0], m * kG * req / kE, 1e-6 * m * kG * req / kE);
  EXPECT_NEAR(C.normal_force[0], m * kG, 1e-6 * m * kG);
  // Stacked straight, up to what the impact leaves: the generator's squares
  // agree to rounding only, and two faces with straddling corners get a contact
  // line tilted by δ/w ≈ 5e-4 (docs/physics.md "Overlapping polygons"), whose
  // sideways push the static friction then holds. Rest, not symmetry, is the
  // point here.
  EXPECT_LT(std::fabs(P.theta[0]), 1e-5);
  EXPECT_LT(std::fabs(P.theta[1]), 1e-5);
  EXPECT_LT(std::fabs(P.x[1] - P.x[0]), 1e-4);
  const double floor_depth = 2 * m * kG * 2 * req / kE / 0.9;  // A_floor / width
  EXPECT_NEAR(P.y[0], 0.45 - floor_depth, 1e-6);
}

TEST(PolygonSettling, AJitteredPileInABoxComesToRest) {
  const std::string box = kFloor +
      "  - {type: half_plane, point: [0, 0], normal: [1, 0], E: " + num(kE) + ", nu: 0, gamma_n: 100}\n"
      "  - {type: half_plane, point: [4, 0], normal: [-1, 0], E: " + num(kE) + ", nu: 0, gamma_n: 100}\n";
  auto b = build(stacked(0.8, 4, 3, box));
  auto& P = b.world().particles;
  double weight = 0;
  for (std::size_t p = 0; p < P.n; ++p) weight += P.mass[p] * kG;
  b.sim->prepare();
  double ke_peak = 0;
  for (int s = 0; s < 10000; ++s) {
    b.sim->step();
    ke_peak = std::max(ke_peak, b.sim->kinetic_energy());
  }
  EXPECT_GT(ke_peak, 1e-3);                             // they did fall and collide
  EXPECT_LT(b.sim->kinetic_energy(), 1e-8 * ke_peak);   // and came to rest
  // The floor carries the weight, less what friction on the side walls holds (none: frictionless sides).
  EXPECT_NEAR(-b.sim->wall_force(0).y, weight, 1e-6 * weight);
  for (std::size_t p = 0; p < P.n; ++p) {
    EXPECT_TRUE(std::isfinite(P.x[p]) && std::isfinite(P.theta[p]));
    EXPECT_GT(P.y[p], 0.0);
    EXPECT_GT(P.x[p], 0.0);
    EXPECT_LT(P.x[p], 4.0);
  }
}

namespace {

// A 0.9 × 0.9 block on a floor, gravity tilted by α along +x: an incline.
struct Incline {
  fracdem::test::Built b;
  Incline(double alpha, double mu, double kt_ratio) {
    const std::string contact = ", nu: 0, gamma_n: 100, mu: " + num(mu) + ", gamma_t: 100, kt_ratio: " + num(kt_ratio) + "}\n";
    b = build("fracdem: 1\n"
              "model: {type: random_polygons, nx: 1, ny: 1, spacing: 1.0, density: 1.0, jitter: 0, shrink: 0.9}\n"
              "walls: [{type: half_plane, point: [0, 0], normal: [0, 1], E: " + num(kE) + contact + "]\n"
              "gravity: {g: [" + num(kG * std::sin(alpha)) + ", " + num(-kG * std::cos(alpha)) + "]}\n"
              "integrator: {type: velocity_verlet, dt: 1e-3}\nstop: {max_steps: 100000}\n");
    b.sim->prepare();
  }
  void run(double seconds) {
    for (int s = 0; s < static_cast<int>(std::lround(seconds / 1e-3)); ++s) b.sim->step();
  }
  fracdem::ParticleState& P() { return b.world().particles; }
};

}  // namespace

TEST(PolygonSettling, StaticFrictionHoldsABlockOnAnInclineBelowTheFrictionAngle) {
  const double alpha = 20 * M_PI / 180;  // tan α = 0.364 < μ = 0.5
  Incline held(alpha, 0.5, 0.5);
  held.run(3.0);
  const double x3 = held.P().x[0];
  held.run(1.0);
  EXPECT_LT(std::fabs(held.P().x[0] - x3), 1e-9);
  EXPECT_LT(std::fabs(held.P().vx[0]), 1e-9);
  // Without the spring (Wittel et al.'s viscous friction) the block creeps at
  // v = g sin α / γ_t: the reason the spring exists.
  Incline creeping(alpha, 0.5, 0.0);
  creeping.run(4.0);
  EXPECT_NEAR(creeping.P().vx[0], kG * std::sin(alpha) / 100, 1e-3 * kG * std::sin(alpha) / 100);
}

TEST(PolygonSettling, ABlockAboveTheFrictionAngleSlidesWithTheCoulombAcceleration) {
  const double alpha = 20 * M_PI / 180, mu = 0.2;  // tan α > μ
  for (double kt : {0.0, 0.5}) {
    Incline s(alpha, mu, kt);
    s.run(2.0);
    const double v2 = s.P().vx[0];
    s.run(1.0);
    const double a = s.P().vx[0] - v2;  // over one second
    const double expected = kG * (std::sin(alpha) - mu * std::cos(alpha));
    EXPECT_NEAR(a, expected, 1e-3 * expected) << "kt_ratio " << kt;
  }
}
