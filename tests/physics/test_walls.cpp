// Rigid walls (issue 4): a disk resting on a half-plane under gravity has the
// Hertz static overlap and the wall carries its weight; an undamped bounce
// returns the speed; a segment is touched at its ends along the end normal.
// Polygons: the overlap-area force E A / (2 r_eq) of a half-plane and of a thick
// segment, the moment of an off-centre push, and the refusal of a thin segment.
// Moving walls report their displacement for load–deflection curves.

#include <cmath>

#include "fracdem/polygon.hpp"
#include "harness.hpp"
#include "plugin_catalog.hpp"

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

// The load–deflection columns: a wall moving at v reports v t as its displacement
// (exact: the wall's position is p0 + v t), a resting one 0.
TEST(Walls, ObservablesReportEachWallsDisplacement) {
  auto b = build(disk("walls: [{type: half_plane, point: [0, -0.5], normal: [0, 1], E: " + num(kE) +
                      ", nu: " + num(kNu) + "},\n"
                      "        {type: segment, a: [-5, 2], b: [5, 2], E: " + num(kE) + ", nu: " + num(kNu) +
                      ", velocity: [0.25, -0.5]}]\n"
                      "integrator: {type: velocity_verlet, dt: 1e-3}\n"));
  b.sim->prepare();
  for (int s = 0; s < 40; ++s) b.sim->step();
  const auto obs = b.sim->observe();
  const double t = b.world().time;
  ASSERT_GT(t, 0.0);
  EXPECT_EQ(obs.get("wall0_ux"), 0.0);
  EXPECT_EQ(obs.get("wall0_uy"), 0.0);
  EXPECT_DOUBLE_EQ(obs.get("wall1_ux"), 0.25 * t);
  EXPECT_DOUBLE_EQ(obs.get("wall1_uy"), -0.5 * t);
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

// ---- Polygons against walls (overlap-area contact, L_c = 2 r_eq) -------------------

namespace {

struct PolygonOnWall {
  fracdem::PluginCatalog catalog;
  std::unique_ptr<fracdem::Wall> wall;
  fracdem::World world;

  PolygonOnWall(const std::string& type, const std::vector<std::pair<std::string, fracdem::ParamValue>>& params,
                const std::vector<fracdem::Vec2>& polygon) {
    fracdem::Params p("walls[0] (" + type + ")");
    for (const char* k : {"gamma_n", "mu", "gamma_t", "kt_ratio", "thickness"}) p.set(k, 0.0);
    p.set("velocity", fracdem::Vec2{0, 0});
    p.set("E", kE);
    p.set("nu", kNu);
    for (auto& [k, v] : params) p.set(k, v);
    wall.reset(dynamic_cast<fracdem::Wall*>(catalog.get("wall", type).descriptor->create(p)));
    auto& P = world.particles;
    P.has_polygons = P.has_rotations = true;
    P.resize(1);
    fracdem::set_polygon(P, 0, polygon, 1.0);
    wall->init(world);
  }
  fracdem::ParticleState& P() { return world.particles; }
  void eval() {
    auto& P = world.particles;
    P.fx[0] = P.fy[0] = P.torque[0] = 0;
    wall->add_forces(world, 0.0);
  }
};

const std::vector<fracdem::Vec2> kUnitSquare = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};

}  // namespace

TEST(Walls, PolygonPressedIntoAHalfPlaneFeelsEAOverTwoReq) {
  // Unit square whose bottom is 0.01 below the wall line y = 0.
  PolygonOnWall s("half_plane", {{"point", fracdem::Vec2{0, -0.49}}, {"normal", fracdem::Vec2{0, 1}}}, kUnitSquare);
  s.eval();
  const double lc = 2 * std::sqrt(1 / M_PI);
  const double f = kE * 0.01 / lc;
  EXPECT_NEAR(s.P().fy[0], f, 1e-9 * f);
  EXPECT_NEAR(s.P().fx[0], 0.0, 1e-12 * f);
  EXPECT_NEAR(s.P().torque[0], 0.0, 1e-12 * f);  // pushed under its centroid
  EXPECT_NEAR(s.wall->force().y, -f, 1e-9 * f);
  // Tilted by 0.2 rad, only the lower corner dips in: a moment (c − x) × F about the centroid.
  s.P().theta[0] = 0.2;
  s.P().y[0] = std::sqrt(0.5) * std::sin(M_PI / 4 + 0.2) - 0.49 - 0.02;  // lowest corner 0.02 deep
  s.eval();
  EXPECT_GT(s.P().fy[0], 0.0);
  EXPECT_NEAR(s.P().fx[0], 0.0, 1e-12);
  EXPECT_LT(s.P().torque[0], 0.0);  // the lowest corner is at x < 0: pushed up there, it turns clockwise
  // Far above the wall: nothing, and energy zero.
  s.P().y[0] = 5;
  s.eval();
  EXPECT_EQ(s.P().fy[0], 0.0);
  EXPECT_EQ(s.wall->energy(s.world, 0), 0.0);
}

TEST(Walls, ThickSegmentPushesAPolygonAlongTheContactLineNormal) {
  // Segment on the x axis, 0.2 thick (top surface y = 0.1); square bottom at 0.09.
  PolygonOnWall s("segment",
                  {{"a", fracdem::Vec2{-2, 0}}, {"b", fracdem::Vec2{2, 0}}, {"thickness", 0.2}}, kUnitSquare);
  s.P().y[0] = 0.59;
  s.eval();
  const double f = kE * 0.01 / (2 * std::sqrt(1 / M_PI));
  EXPECT_NEAR(s.P().fy[0], f, 1e-9 * f);
  EXPECT_NEAR(s.P().fx[0], 0.0, 1e-9 * f);
  // Over the end x = 2 by three quarters: overlap [1.75, 2] × [0.09, 0.1], a
  // quarter of the area; the contact line runs from (1.75, 0.1) to (2, 0.09), so
  // the push tilts outwards, normal ∝ (0.01, 0.25).
  s.P().x[0] = 2.25;
  s.eval();
  const double len = std::hypot(0.01, 0.25);
  EXPECT_NEAR(s.P().fx[0], 0.25 * f * 0.01 / len, 1e-9 * f);
  EXPECT_NEAR(s.P().fy[0], 0.25 * f * 0.25 / len, 1e-9 * f);
}

TEST(Walls, SegmentWithoutThicknessRefusesPolygons) {
  try {
    PolygonOnWall s("segment", {{"a", fracdem::Vec2{-2, 0}}, {"b", fracdem::Vec2{2, 0}}}, kUnitSquare);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("thickness"), std::string::npos) << e.what();
  }
}
