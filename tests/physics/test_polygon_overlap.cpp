// Polygon contact, Wittel et al. Eqs. 5–6 / docs/physics.md "Overlapping polygons": the
// overlap geometry against hand-computed areas, centroids and contact lines
// (offset squares, square and triangle, rotated hexagons, the documented
// degenerate cases), its symmetry under exchange of the two polygons, and the
// contact law: F_n = E A / L_c along the contact normal, Newton's third law
// with zero total moment about the origin, invariance under a rigid rotation,
// damping, and a force that is continuous as one polygon slides across a vertex
// of the other.
//
// Tolerances: the geometry is a handful of double operations on O(1)
// coordinates, so hand values hold to 1e-12 (absolute, lengths of order 1).

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "fracdem/convex_overlap.hpp"
#include "fracdem/polygon.hpp"
#include "harness.hpp"
#include "plugin_catalog.hpp"

using fracdem::ConvexOverlap;
using fracdem::Vec2;

namespace {

constexpr double kTol = 1e-12;

struct Poly {
  std::vector<double> x, y;
  double cx = 0, cy = 0;  // reference point (centroid)
};

Poly make(const std::vector<Vec2>& v) {
  Poly p;
  for (auto& q : v) p.x.push_back(q.x), p.y.push_back(q.y);
  const auto g = fracdem::polygon_geometry(v.data(), v.size());
  p.cx = g.cx, p.cy = g.cy;
  return p;
}

Poly box(double x0, double y0, double x1, double y1) { return make({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}); }

// Regular hexagon of circumradius 1 about (cx, cy), vertices at angles α + kπ/3.
Poly hexagon(double cx, double cy, double alpha) {
  std::vector<Vec2> v;
  for (int k = 0; k < 6; ++k) v.push_back({cx + std::cos(alpha + k * M_PI / 3), cy + std::sin(alpha + k * M_PI / 3)});
  return make(v);
}

bool overlap(const Poly& a, const Poly& b, ConvexOverlap& o) {
  return fracdem::convex_overlap(a.x.data(), a.y.data(), a.x.size(), b.x.data(), b.y.data(), b.x.size(), a.cx, a.cy,
                                 b.cx, b.cy, o);
}

}  // namespace

TEST(ConvexOverlap, OffsetSquares) {
  ConvexOverlap o;
  ASSERT_TRUE(overlap(box(0, 0, 2, 2), box(1, 0.5, 3, 2.5), o));
  EXPECT_NEAR(o.area, 1.5, kTol);  // [1, 2] × [0.5, 2]
  EXPECT_NEAR(o.cx, 1.5, kTol);
  EXPECT_NEAR(o.cy, 1.25, kTol);
  EXPECT_EQ(o.crossings, 2);  // (1, 2) and (2, 0.5)
  EXPECT_NEAR(o.line_length, std::sqrt(1 + 1.5 * 1.5), kTol);
  EXPECT_NEAR(o.nx, 1.5 / std::sqrt(3.25), kTol);  // ⟂ (1, −1.5), towards B
  EXPECT_NEAR(o.ny, 1.0 / std::sqrt(3.25), kTol);
}

TEST(ConvexOverlap, SquareAndTriangleWithOneVertexInside) {
  // Triangle vertex (1.5, 1) inside [0, 2]²; its edges leave through x = 2 at y = 2/3 and 4/3.
  ConvexOverlap o;
  ASSERT_TRUE(overlap(box(0, 0, 2, 2), make({{1.5, 1}, {3, 0}, {3, 2}}), o));
  EXPECT_NEAR(o.area, 1.0 / 6.0, kTol);
  EXPECT_NEAR(o.cx, 11.0 / 6.0, kTol);
  EXPECT_NEAR(o.cy, 1.0, kTol);
  EXPECT_EQ(o.crossings, 2);
  EXPECT_NEAR(o.line_length, 2.0 / 3.0, kTol);
  EXPECT_NEAR(o.nx, 1.0, kTol);
  EXPECT_NEAR(o.ny, 0.0, kTol);
}

TEST(ConvexOverlap, SquareAndTriangleCrossingFourTimesUsesTheFarthestCrossings) {
  // Right triangle (1,1), (2.5,1), (1,2.5) over [0, 2]²: the square [1, 2]² minus
  // the corner x + y > 3.5 (area 1/8, centroid (11/6, 11/6)). Four crossings:
  // (2, 1), (2, 1.5), (1.5, 2), (1, 2); the farthest pair is (2, 1)–(1, 2).
  ConvexOverlap o;
  ASSERT_TRUE(overlap(box(0, 0, 2, 2), make({{1, 1}, {2.5, 1}, {1, 2.5}}), o));
  EXPECT_NEAR(o.area, 0.875, kTol);
  const double c = (1.5 - 0.125 * 11.0 / 6.0) / 0.875;
  EXPECT_NEAR(o.cx, c, kTol);
  EXPECT_NEAR(o.cy, c, kTol);
  EXPECT_EQ(o.crossings, 4);
  EXPECT_NEAR(o.line_length, std::sqrt(2.0), kTol);
  EXPECT_NEAR(o.nx, std::sqrt(0.5), kTol);
  EXPECT_NEAR(o.ny, std::sqrt(0.5), kTol);
}

TEST(ConvexOverlap, RotatedHexagonsFaceToFace) {
  // Flat sides facing (vertices at 30°, 90°, …), centres √3 − δ apart: the overlap
  // is a thin hexagon of area δ + δ²/(2√3), centroid on the centre line at the
  // middle of the gap, crossings at ±(½ + δ/(2√3)) across it. The whole
  // configuration turned by α gives the same values, turned.
  const double s3 = std::sqrt(3.0);
  for (double alpha : {0.0, 0.3, 1.0, -2.2}) {
    for (double delta : {1e-3, 0.05, 0.2}) {
      const double ca = std::cos(alpha), sa = std::sin(alpha), d = s3 - delta;
      ConvexOverlap o;
      const double v0 = alpha + M_PI / 6;  // first vertex angle: a flat side faces along α
      ASSERT_TRUE(overlap(hexagon(0, 0, v0), hexagon(d * ca, d * sa, v0), o));
      EXPECT_NEAR(o.area, delta + delta * delta / (2 * s3), kTol) << alpha << " " << delta;
      const double m = s3 / 2 - delta / 2;  // centroid along the centre line
      EXPECT_NEAR(o.cx, m * ca, kTol);
      EXPECT_NEAR(o.cy, m * sa, kTol);
      EXPECT_EQ(o.crossings, 2);
      EXPECT_NEAR(o.line_length, 1 + delta / s3, kTol);
      EXPECT_NEAR(o.nx, ca, kTol);
      EXPECT_NEAR(o.ny, sa, kTol);
    }
  }
}

TEST(ConvexOverlap, DegenerateCasesAreFiniteAndDocumented) {
  ConvexOverlap o;
  // Shared edge, shared vertex, vertex on an edge: touching, no area.
  EXPECT_FALSE(overlap(box(0, 0, 1, 1), box(1, 0, 2, 1), o));
  EXPECT_EQ(o.area, 0.0);
  EXPECT_FALSE(overlap(box(0, 0, 1, 1), box(1, 1, 2, 2), o));
  EXPECT_FALSE(overlap(box(0, 0, 1, 1), make({{1, 0.5}, {2, 0}, {2, 1}}), o));
  EXPECT_FALSE(overlap(box(0, 0, 1, 1), box(3, 3, 4, 4), o));  // apart
  // Collinear edges: [0,2]² and [1,3]×[0,2] share the lines y = 0 and y = 2.
  ASSERT_TRUE(overlap(box(0, 0, 2, 2), box(1, 0, 3, 2), o));
  EXPECT_NEAR(o.area, 2.0, kTol);
  EXPECT_NEAR(o.cx, 1.5, kTol);
  EXPECT_NEAR(o.cy, 1.0, kTol);
  EXPECT_NEAR(std::hypot(o.nx, o.ny), 1.0, kTol);
  EXPECT_GT(o.nx, 0.0);  // from A towards B
  // One inside the other: no crossing, n along the centre line.
  ASSERT_TRUE(overlap(box(0, 0, 4, 4), box(2, 1, 3, 2), o));
  EXPECT_NEAR(o.area, 1.0, kTol);
  EXPECT_EQ(o.crossings, 0);
  EXPECT_EQ(o.line_length, 0.0);
  EXPECT_NEAR(o.nx, 0.5 / std::hypot(0.5, 0.5), kTol);
  EXPECT_NEAR(o.ny, -0.5 / std::hypot(0.5, 0.5), kTol);
  // Identical polygons: full area, normal (1, 0).
  ASSERT_TRUE(overlap(box(0, 0, 1, 1), box(0, 0, 1, 1), o));
  EXPECT_NEAR(o.area, 1.0, kTol);
  EXPECT_EQ(o.nx, 1.0);
  EXPECT_EQ(o.ny, 0.0);
}

TEST(ConvexOverlap, HalfPlane) {
  // Unit square standing on the wall y = 0.1 (particles above, normal +y).
  const Poly b = box(0, 0, 1, 1);
  ConvexOverlap o;
  ASSERT_TRUE(fracdem::halfplane_overlap(b.x.data(), b.y.data(), 4, 0.3, 0.1, 0, 1, o));
  EXPECT_NEAR(o.area, 0.1, kTol);
  EXPECT_NEAR(o.cx, 0.5, kTol);
  EXPECT_NEAR(o.cy, 0.05, kTol);
  EXPECT_NEAR(o.line_length, 1.0, kTol);
  EXPECT_EQ(o.nx, 0.0);
  EXPECT_EQ(o.ny, 1.0);
  EXPECT_FALSE(fracdem::halfplane_overlap(b.x.data(), b.y.data(), 4, 0, 0, 0, 1, o));  // resting exactly on it
  // Tilted wall through (0, 0) with normal (1, 1)/√2 cuts the corner triangle of
  // the square [−0.5, 0.5]² below x + y = 0: half the square.
  const Poly c = box(-0.5, -0.5, 0.5, 0.5);
  ASSERT_TRUE(fracdem::halfplane_overlap(c.x.data(), c.y.data(), 4, 0, 0, std::sqrt(0.5), std::sqrt(0.5), o));
  EXPECT_NEAR(o.area, 0.5, kTol);
  EXPECT_NEAR(o.cx, -1.0 / 6.0, kTol);
  EXPECT_NEAR(o.cy, -1.0 / 6.0, kTol);
}

TEST(ConvexOverlap, ExchangingThePolygonsGivesTheSameRegionAndTheOppositeNormal) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  auto random_polygon = [&](double cx, double cy) {
    const int n = 3 + static_cast<int>(u(rng) * 8);
    std::vector<double> ang;
    for (int k = 0; k < n; ++k) ang.push_back(2 * M_PI * u(rng));
    std::sort(ang.begin(), ang.end());
    std::vector<Vec2> v;  // on a circle: convex, counter-clockwise
    for (double a : ang) v.push_back({cx + std::cos(a), cy + std::sin(a)});
    return make(v);
  };
  int touching = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Poly a = random_polygon(0, 0), b = random_polygon(2.4 * u(rng) - 1.2, 2.4 * u(rng) - 1.2);
    ConvexOverlap ab, ba;
    const bool hit = overlap(a, b, ab);
    ASSERT_EQ(hit, overlap(b, a, ba));
    if (!hit) continue;
    ++touching;
    EXPECT_NEAR(ab.area, ba.area, kTol) << trial;
    EXPECT_NEAR(ab.cx, ba.cx, 1e-9) << trial;  // centroid of a sliver: division by a small area
    EXPECT_NEAR(ab.cy, ba.cy, 1e-9) << trial;
    EXPECT_EQ(ab.crossings, ba.crossings) << trial;
    EXPECT_NEAR(ab.nx, -ba.nx, 1e-9) << trial;
    EXPECT_NEAR(ab.ny, -ba.ny, 1e-9) << trial;
    EXPECT_TRUE(std::isfinite(ab.cx) && std::isfinite(ab.nx));
  }
  EXPECT_GT(touching, 500);  // the sample exercises the overlap, not only the rejection
}

// ---- The contact law, on a hand-built world ----------------------------------------

namespace {

struct Pair {
  fracdem::PluginCatalog catalog;
  std::unique_ptr<fracdem::ContactLaw> law;
  fracdem::World world;
  fracdem::ContactTable table;

  Pair(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double E, double gamma_n = 0, double mu = 0,
       double gamma_t = 0) {
    fracdem::Params p("contacts[0] (polygon_overlap)");
    p.set("E", E);
    p.set("gamma_n", gamma_n);
    p.set("mu", mu);
    p.set("gamma_t", gamma_t);
    p.set("kt_ratio", 0.0);
    auto* raw = catalog.get("contact", "polygon_overlap").descriptor->create(p);
    law.reset(dynamic_cast<fracdem::ContactLaw*>(raw));
    auto& P = world.particles;
    P.has_polygons = P.has_rotations = true;
    P.resize(2);
    fracdem::set_polygon(P, 0, a, 1.0);
    fracdem::set_polygon(P, 1, b, 1.0);
    table.i = {0};
    table.j = {1};
    table.finalize(2, true);
    law->init(world);
  }
  fracdem::ParticleState& P() { return world.particles; }
  // Force on j and the moments, at the current state.
  void eval() { law->compute(world.particles, table); }
  double fjx() const { return -table.fxi[0]; }
  double fjy() const { return -table.fyi[0]; }
};

std::vector<Vec2> square(double cx, double cy, double h) {
  return {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}};
}

}  // namespace

TEST(PolygonOverlap, NormalForceIsEAOverLcAlongTheContactNormal) {
  const double E = 1e4;
  Pair s(square(0, 0, 1), square(1, 0.5, 1), E);  // the offset squares of the geometry test
  s.eval();
  const double lc = std::sqrt(4 / M_PI);  // equal squares: L_c = r_eq = √(A/π)
  const double f = E * 1.5 / lc;
  const double nx = 1.5 / std::sqrt(3.25), ny = 1.0 / std::sqrt(3.25);
  EXPECT_NEAR(s.fjx(), f * nx, 1e-12 * f);
  EXPECT_NEAR(s.fjy(), f * ny, 1e-12 * f);
  EXPECT_NEAR(s.table.normal_force[0], f, 1e-12 * f);
  EXPECT_NEAR(s.table.overlap[0], 1.5, 1e-12);
  // Third law is built into the slots (j gets −(force on i)); the moments about
  // the origin: x_i × F_i + τ_i + x_j × F_j + τ_j = 0.
  auto& P = s.P();
  const double Fix = s.table.fxi[0], Fiy = s.table.fyi[0];
  const double total = P.x[0] * Fiy - P.y[0] * Fix + s.table.ti[0] + P.x[1] * (-Fiy) - P.y[1] * (-Fix) + s.table.tj[0];
  EXPECT_NEAR(total, 0.0, 1e-12 * f);
  EXPECT_GT(std::fabs(s.table.tj[0]), 1e-3 * f);  // off the centre line: real moments
}

TEST(PolygonOverlap, RigidRotationOfThePairRotatesTheForce) {
  const double E = 1e4;
  Pair s(square(0, 0, 1), {{0.5, -0.2}, {2.5, 0.3}, {1.2, 1.9}}, E);  // a square and a triangle
  s.eval();
  const double fx0 = s.fjx(), fy0 = s.fjy(), tj0 = s.table.tj[0], ti0 = s.table.ti[0];
  ASSERT_GT(std::hypot(fx0, fy0), 0.0);
  // Turn the whole pair by β about the origin: positions rotate, θ grows by β.
  const double beta = 0.7, cb = std::cos(beta), sb = std::sin(beta);
  auto& P = s.P();
  for (int p = 0; p < 2; ++p) {
    const double x = P.x[p], y = P.y[p];
    P.x[p] = cb * x - sb * y;
    P.y[p] = sb * x + cb * y;
    P.theta[p] += beta;
  }
  s.eval();
  const double f = std::hypot(fx0, fy0);
  EXPECT_NEAR(s.fjx(), cb * fx0 - sb * fy0, 1e-11 * f);
  EXPECT_NEAR(s.fjy(), sb * fx0 + cb * fy0, 1e-11 * f);
  EXPECT_NEAR(s.table.tj[0], tj0, 1e-11 * f);  // moments are invariant
  EXPECT_NEAR(s.table.ti[0], ti0, 1e-11 * f);
}

TEST(PolygonOverlap, DampingOpposesTheNormalApproachAndFrictionTheSliding) {
  const double E = 1e4;
  Pair s(square(0, 0, 1), square(1.9, 0, 1), E, /*gamma_n=*/10, /*mu=*/0.5, /*gamma_t=*/1e3);
  auto& P = s.P();
  s.eval();
  const double f_static = s.fjx();
  EXPECT_NEAR(f_static, E * 0.2 / std::sqrt(4 / M_PI), 1e-9 * f_static);
  EXPECT_NEAR(s.fjy(), 0.0, 1e-12 * f_static);
  P.vx[1] = -0.1;  // approaching
  s.eval();
  const double meff = 2.0;  // masses 4 and 4
  EXPECT_NEAR(s.fjx() - f_static, 10 * meff * 0.1, 1e-9 * f_static);
  P.vx[1] = 0;
  P.vy[1] = 1.0;  // sliding up along i: friction pulls j down, capped at μ F_n
  s.eval();
  EXPECT_NEAR(s.fjy(), -0.5 * f_static, 1e-9 * f_static);
  // The moment of the friction force about each centre: the force acts at the
  // overlap centroid (0.95, 0), so j (centre 1.9) gets (c − x_j) × F.
  EXPECT_NEAR(s.table.tj[0], (0.95 - 1.9) * s.fjy(), 1e-9 * f_static);
}

TEST(PolygonOverlap, ForceIsContinuousAsOnePolygonSlidesAcrossAVertex) {
  // Square j (side 1) at a fixed overlap depth above the pentagon-like roof of i,
  // sliding along x across the apex of i at (0, 1). A jump would not shrink when
  // the sampling step is halved; a continuous (Lipschitz) force shrinks ∝ step.
  const double E = 1e4;
  const std::vector<Vec2> roof = {{-1, -1}, {1, -1}, {1, 0.6}, {0, 1}, {-1, 0.6}};
  auto max_jump = [&](double h) {
    Pair s(roof, square(-1.5, 1.45, 0.5), E);
    auto& P = s.P();
    double worst = 0, fx_prev = 0, fy_prev = 0;
    bool first = true;
    for (double x = -1.5; x <= 1.5 + 1e-12; x += h) {
      P.x[1] = x;
      s.eval();
      if (!first) worst = std::max(worst, std::hypot(s.fjx() - fx_prev, s.fjy() - fy_prev));
      fx_prev = s.fjx(), fy_prev = s.fjy();
      first = false;
      EXPECT_TRUE(std::isfinite(fx_prev) && std::isfinite(fy_prev));
    }
    return worst;
  };
  const double j1 = max_jump(1e-3), j2 = max_jump(5e-4);
  EXPECT_GT(j1, 0.0);
  EXPECT_NEAR(j1 / j2, 2.0, 0.3) << "largest force jump per sample " << j1 << " at h, " << j2 << " at h/2";
}

TEST(ConvexOverlap, CollinearSidesCountAsOneCrossingAtTheirMidpoint) {
  // Two aligned squares, B pressed 0.1 into A from above: the shared vertical
  // sides give crossings at their midpoints, so the contact line is horizontal
  // and the normal vertical, whichever polygon is clipped.
  ConvexOverlap ab, ba;
  ASSERT_TRUE(overlap(box(0, 0, 1, 1), box(0, 0.9, 1, 1.9), ab));
  ASSERT_TRUE(overlap(box(0, 0.9, 1, 1.9), box(0, 0, 1, 1), ba));
  for (const ConvexOverlap* o : {&ab, &ba}) {
    EXPECT_NEAR(o->area, 0.1, kTol);
    EXPECT_EQ(o->crossings, 2);
    EXPECT_NEAR(o->line_length, 1.0, kTol);
    EXPECT_NEAR(std::fabs(o->ny), 1.0, kTol);
    EXPECT_NEAR(o->nx, 0.0, kTol);
    EXPECT_NEAR(o->p1y, 0.95, kTol);
    EXPECT_NEAR(o->p2y, 0.95, kTol);
  }
  EXPECT_GT(ab.ny, 0.0);
  EXPECT_LT(ba.ny, 0.0);
}
