// Disks among polygons (issue 20, docs/physics.md "Disks among polygons"): the
// overlap of a circle and a convex polygon, and of two circles, against analytic
// values (circular segment over a square's edge, a quarter disk at a vertex, the
// disk inside, the polygon inside, the lens of two circles); additivity and
// rotation invariance on random configurations; polygon_overlap's force on a
// disk–polygon and a disk–disk pair (E A / L_c along the face normal, at the
// centroid, moments balanced); an undamped, frictionless disk–square collision
// that conserves energy; and a mixed scene from random_polygons' disk_fraction.
//
// Tolerances. The geometry is a few dozen double operations on coordinates of
// order 1, so analytic values hold to 1e-13 absolute (1e-12 where a result is a
// sum over random configurations); measured: 6e-17 for the segments' areas,
// 1e-16 for their centroids, 0 and 3e-17 for the quarter disk, 4e-16 relative
// for the lenses. A shallow contact is checked relative to its own (tiny) area,
// to 1e-10: the crossing points carry an absolute rounding of about 1e-16 r,
// which at δ = 1e-8 r is 5e-13 of the chord 2e-4 r, and the area is cubic in
// the chord (measured 1e-15, 9e-14, 1.5e-12 at δ = 1e-4, 1e-6, 1e-8 r). Forces
// follow from the area by two operations: 1e-12 relative.

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "circle_overlap.hpp"
#include "fracdem/contact_law.hpp"
#include "fracdem/polygon.hpp"
#include "harness.hpp"
#include "plugin_catalog.hpp"

using fracdem::ConvexOverlap;
using fracdem::Vec2;
namespace circle = fracdem::circle_overlap;

namespace {

constexpr double kTol = 1e-13;

struct Poly {
  std::vector<double> x, y;
};

Poly box(double x0, double y0, double x1, double y1) { return {{x0, x1, x1, x0}, {y0, y0, y1, y1}}; }

bool disk_poly(double cx, double cy, double r, const Poly& p, ConvexOverlap& o) {
  return circle::circle_polygon(cx, cy, r, p.x.data(), p.y.data(), p.x.size(), o);
}

// Area of the circular segment whose chord is at distance u from the centre,
// (r²/2)(x − sin x) with x = 2 acos(u/r), in long double with its own series
// for small x: a reference independent of circle_overlap.hpp's.
double segment_area(double r, double u) {
  const long double x = 2 * std::acos(static_cast<long double>(u) / r);
  long double xs;
  if (x > 0.5L) {
    xs = x - std::sin(x);
  } else {
    long double term = x * x * x / 6, sum = 0;
    for (int k = 3; k < 40; k += 2) sum += term, term *= -x * x / ((k + 1) * (k + 2));
    xs = sum;
  }
  return static_cast<double>(0.5L * r * r * xs);
}

}  // namespace

TEST(CircleOverlap, CircleOverASquaresEdgeIsTheCircularSegment) {
  // Square [−1, 1]²; circle of radius 0.5 with its centre u above the top edge.
  const double r = 0.5;
  for (double u0 : {-0.4, -0.1, 0.0, 0.2, 0.45}) {
    ConvexOverlap o;
    ASSERT_TRUE(disk_poly(0.3, 1 + u0, r, box(-1, -1, 1, 1), o)) << u0;
    const double u = (1 + u0) - 1;  // the distance as the centre holds it (exact: Sterbenz)
    const double A = segment_area(r, u), h = std::sqrt(r * r - u * u);
    EXPECT_NEAR(o.area, A, kTol) << u;
    EXPECT_NEAR(o.cx, 0.3, kTol) << u;
    EXPECT_NEAR(o.cy, 1 + u - 2.0 / 3.0 * h * h * h / A, kTol) << u;  // first moment (2/3) h³ about the centre
    EXPECT_EQ(o.crossings, 2) << u;
    EXPECT_NEAR(o.line_length, 2 * h, kTol) << u;  // the chord on the edge
    fracdem::orient_contact_normal(o, 0.3, 1 + u, 0, 0);            // disk A, square B: n points down
    EXPECT_NEAR(o.nx, 0.0, kTol);
    EXPECT_NEAR(o.ny, -1.0, kTol);
  }
}

TEST(CircleOverlap, AShallowContactKeepsItsRelativePrecision) {
  const double r = 0.5;
  for (double delta : {1e-4, 1e-6, 1e-8}) {
    ConvexOverlap o;
    const double yc = 1 + r - delta;
    ASSERT_TRUE(disk_poly(0.1, yc, r, box(-1, -1, 1, 1), o));
    // The depth as the centre holds it: yc carries an absolute rounding of
    // 1e-16, which is 1e-8 of δ = 1e-8; yc − 1 is exact (Sterbenz).
    const double A = segment_area(r, yc - 1);
    EXPECT_NEAR(o.area, A, 1e-10 * A) << "depth " << delta;
    // Leading order (4/3) √(2r) δ^(3/2): the area is the Hertz-like law's.
    EXPECT_NEAR(o.area, 4.0 / 3.0 * std::sqrt(2 * r) * std::pow(delta, 1.5), 1e-3 * A);
  }
}

TEST(CircleOverlap, CircleCentredOnAVertexIsAQuarterDisk) {
  const double r = 0.5;
  ConvexOverlap o;
  ASSERT_TRUE(disk_poly(0, 0, r, box(0, 0, 1, 1), o));
  EXPECT_NEAR(o.area, M_PI * r * r / 4, kTol);
  EXPECT_NEAR(o.cx, 4 * r / (3 * M_PI), kTol);  // centroid of a quarter disk
  EXPECT_NEAR(o.cy, 4 * r / (3 * M_PI), kTol);
  EXPECT_EQ(o.crossings, 2);  // (r, 0) and (0, r)
  EXPECT_NEAR(o.line_length, r * std::sqrt(2.0), kTol);
  fracdem::orient_contact_normal(o, 0.5, 0.5, 0, 0);  // square A (centre (½, ½)) to disk B: along the diagonal, outwards
  EXPECT_NEAR(o.nx, -std::sqrt(0.5), kTol);
  EXPECT_NEAR(o.ny, -std::sqrt(0.5), kTol);
}

TEST(CircleOverlap, DiskInsideAndPolygonInside) {
  ConvexOverlap o;
  ASSERT_TRUE(disk_poly(0.2, -0.1, 0.3, box(-1, -1, 1, 1), o));  // the disk inside the square
  EXPECT_NEAR(o.area, M_PI * 0.09, kTol);
  EXPECT_NEAR(o.cx, 0.2, kTol);
  EXPECT_NEAR(o.cy, -0.1, kTol);
  EXPECT_EQ(o.crossings, 0);
  EXPECT_EQ(o.line_length, 0.0);
  ASSERT_TRUE(disk_poly(0.1, 0, 2.0, box(-1, -1, 1, 1), o));  // the square inside the disk
  EXPECT_NEAR(o.area, 4.0, kTol);
  EXPECT_NEAR(o.cx, 0.0, kTol);
  EXPECT_NEAR(o.cy, 0.0, kTol);
  EXPECT_EQ(o.crossings, 0);
  // Apart, touching an edge, touching a vertex: no area.
  EXPECT_FALSE(disk_poly(0, 1.6, 0.5, box(-1, -1, 1, 1), o));
  EXPECT_FALSE(disk_poly(0, 1.5, 0.5, box(-1, -1, 1, 1), o));
  EXPECT_FALSE(disk_poly(1.375, 1.5, 0.625, box(-1, -1, 1, 1), o));  // 0.375² + 0.5² = 0.625², exactly
  EXPECT_EQ(o.area, 0.0);
}

TEST(CircleOverlap, AreasAddUpOverTwoHalvesAndRotateWithTheConfiguration) {
  // A square cut into two rectangles: the overlaps of any circle add up, area
  // and first moment; and a rigid rotation of circle and polygon leaves the area
  // and rotates the centroid. 2000 random circles of radius 0.1 to 1.5.
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> pos(-1.8, 1.8), rad(0.1, 1.5), ang(0, 2 * M_PI), cut(-0.9, 0.9);
  int touching = 0;
  for (int n = 0; n < 2000; ++n) {
    const double cx = pos(rng), cy = pos(rng), r = rad(rng), xc = cut(rng);
    ConvexOverlap w, a, b;
    const bool hw = disk_poly(cx, cy, r, box(-1, -1, 1, 1), w);
    const bool ha = disk_poly(cx, cy, r, box(-1, -1, xc, 1), a);
    const bool hb = disk_poly(cx, cy, r, box(xc, -1, 1, 1), b);
    EXPECT_EQ(hw, ha || hb);
    if (!hw) continue;
    ++touching;
    EXPECT_NEAR(w.area, a.area + b.area, 1e-12);
    EXPECT_NEAR(w.area * w.cx, a.area * a.cx + b.area * b.cx, 1e-12);
    EXPECT_NEAR(w.area * w.cy, a.area * a.cy + b.area * b.cy, 1e-12);
    // Rotated by β about the origin (vertices and centre).
    const double beta = ang(rng), c = std::cos(beta), s = std::sin(beta);
    Poly q = box(-1, -1, 1, 1);
    for (std::size_t k = 0; k < 4; ++k) {
      const double x = q.x[k], y = q.y[k];
      q.x[k] = c * x - s * y, q.y[k] = s * x + c * y;
    }
    ConvexOverlap t;
    ASSERT_TRUE(disk_poly(c * cx - s * cy, s * cx + c * cy, r, q, t));
    EXPECT_NEAR(t.area, w.area, 1e-12);
    EXPECT_NEAR(t.cx, c * w.cx - s * w.cy, 1e-12);
    EXPECT_NEAR(t.cy, s * w.cx + c * w.cy, 1e-12);
  }
  EXPECT_GT(touching, 1000);
}

TEST(CircleOverlap, TwoCirclesOverlapInTheirLens) {
  // Equal radii: A = 2 r² acos(d / 2r) − (d/2) √(4 r² − d²), centroid halfway.
  const double r = 0.5;
  for (double d0 : {0.2, 0.7, 0.99, 0.999999}) {
    ConvexOverlap o;
    const double x1 = 0.1 + d0 * 0.6, y1 = 0.2 + d0 * 0.8;
    ASSERT_TRUE(circle::circle_circle(0.1, 0.2, r, x1, y1, r, o));
    // 2 r² acos(d/2r) − (d/2) √(4r² − d²) is twice the segment at d/2; the
    // distance as the centres hold it (1e-16 of rounding, 1e-10 of δ = 1e-6).
    const double d = std::hypot(x1 - 0.1, y1 - 0.2), A = 2 * segment_area(r, 0.5 * d);
    EXPECT_NEAR(o.area, A, 1e-9 * A + kTol) << d;
    EXPECT_NEAR(o.cx, 0.1 + 0.5 * d * 0.6, kTol);
    EXPECT_NEAR(o.cy, 0.2 + 0.5 * d * 0.8, kTol);
    EXPECT_NEAR(o.line_length, std::sqrt(4 * r * r - d * d), kTol);
    fracdem::orient_contact_normal(o, 0.1, 0.2, 0.1 + d * 0.6, 0.2 + d * 0.8);
    EXPECT_NEAR(o.nx, 0.6, kTol);
    EXPECT_NEAR(o.ny, 0.8, kTol);
  }
  // Unequal radii: the sum of the two segments cut by the common chord, and
  // the lens integral's derivative is the lens area (central differences).
  const double r0 = 0.4, r1 = 0.7, d = 0.9;
  const double a = (d * d + r0 * r0 - r1 * r1) / (2 * d);
  ConvexOverlap o;
  ASSERT_TRUE(circle::circle_circle(0, 0, r0, d, 0, r1, o));
  EXPECT_NEAR(o.area, segment_area(r0, a) + segment_area(r1, d - a), kTol);
  const double h = 1e-5;
  const double dU = (circle::lens_depth_integral(r0, r1, d - h) - circle::lens_depth_integral(r0, r1, d + h)) / (2 * h);
  EXPECT_NEAR(dU, o.area, 1e-8);  // central difference: O(h²) ≈ 1e-10, rounding 1e-16 / h
  // One inside the other: the smaller disk.
  ASSERT_TRUE(circle::circle_circle(0, 0, 0.2, 0.3, 0, 0.7, o));
  EXPECT_NEAR(o.area, M_PI * 0.04, kTol);
  EXPECT_EQ(o.cx, 0.0);
  EXPECT_FALSE(circle::circle_circle(0, 0, 0.5, 1.0, 0, 0.5, o));  // touching
}

TEST(CircleOverlap, TheSegmentIntegralIsTheEnergyOfADiskOnAFace) {
  // r³ f(θ) = ∫₀^δ A_seg dδ: its derivative in δ = r (1 − cos θ) is the segment area.
  const double r = 0.5;
  for (double theta : {0.01, 0.3, 0.99, 1.01, 2.0, 3.0}) {
    const double h = 1e-6, d = r * (1 - std::cos(theta));
    const auto U = [&](double dd) { return r * r * r * circle::segment_depth_integral(std::acos(1 - dd / r)); };
    const double dU = (U(d + h) - U(d - h)) / (2 * h);
    EXPECT_NEAR(dU, segment_area(r, r - d), 1e-8 * std::max(1.0, 1 / theta)) << theta;
  }
  EXPECT_NEAR(circle::segment_depth_integral(M_PI), M_PI, 1e-15);  // the whole disk through the face
}

// ---- polygon_overlap with disks, on a hand-built world -------------------------------

namespace {

// Particles: disks (radius > 0, no vertices) and polygons, density 1; all pairs
// i < j in the contact table.
struct Mixed {
  fracdem::PluginCatalog catalog;
  std::unique_ptr<fracdem::ContactLaw> law;
  fracdem::World world;
  fracdem::ContactTable table;

  struct Body {
    double r = 0;                 // > 0: a disk of this radius at c
    Vec2 c{0, 0};
    std::vector<Vec2> vertices;   // else a polygon (world vertices)
  };

  Mixed(const std::vector<Body>& bodies, double E, double gamma_n = 0, double mu = 0, double gamma_t = 0,
        double kt_ratio = 0) {
    fracdem::Params p("contacts[0] (polygon_overlap)");
    p.set("E", E);
    p.set("gamma_n", gamma_n);
    p.set("mu", mu);
    p.set("gamma_t", gamma_t);
    p.set("kt_ratio", kt_ratio);
    law.reset(dynamic_cast<fracdem::ContactLaw*>(catalog.get("contact", "polygon_overlap").descriptor->create(p)));
    auto& P = world.particles;
    P.has_polygons = P.has_rotations = true;
    P.resize(bodies.size());
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const Body& b = bodies[k];
      if (b.r > 0) {
        P.x[k] = b.c.x, P.y[k] = b.c.y, P.radius[k] = b.r;
        P.mass[k] = M_PI * b.r * b.r;
        P.inertia[k] = 0.5 * P.mass[k] * b.r * b.r;
      } else {
        fracdem::set_polygon(P, k, b.vertices, 1.0);
      }
    }
    for (std::size_t q = 1; q <= P.n; ++q)  // trailing disks
      P.vertex_offset[q] = std::max(P.vertex_offset[q], P.vertex_offset[q - 1]);
    for (std::uint32_t i = 0; i < P.n; ++i)
      for (std::uint32_t j = i + 1; j < P.n; ++j) table.i.push_back(i), table.j.push_back(j);
    if (mu > 0 && kt_ratio > 0) table.keep_slip = true;
    law->init(world);
    table.finalize(P.n, true);
  }
  fracdem::ParticleState& P() { return world.particles; }
  void eval(double dt = 0) {
    table.dt = dt;
    law->compute(world.particles, table);
  }
  // Forces and torques on every particle from the slots (the kernel's gather).
  void gather(std::vector<double>& fx, std::vector<double>& fy, std::vector<double>& tq) const {
    const std::size_t n = world.particles.n;
    fx.assign(n, 0.0), fy.assign(n, 0.0), tq.assign(n, 0.0);
    for (std::size_t c = 0; c < table.size(); ++c) {
      fx[table.i[c]] += table.fxi[c], fy[table.i[c]] += table.fyi[c], tq[table.i[c]] += table.ti[c];
      fx[table.j[c]] -= table.fxi[c], fy[table.j[c]] -= table.fyi[c], tq[table.j[c]] += table.tj[c];
    }
  }
};

std::vector<Vec2> square(double cx, double cy, double h) {
  return {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}};
}

Mixed::Body disk(double x, double y, double r) { return {r, {x, y}, {}}; }
Mixed::Body polygon(std::vector<Vec2> v) { return {0, {0, 0}, std::move(v)}; }

}  // namespace

TEST(MixedContacts, DiskOnAFaceFeelsEAOverLcAlongTheFaceNormal) {
  // Square (side 2, centre origin) as particle 0, a disk of radius 0.5 pressed
  // u = 0.4 from its centre into the top face, off the square's centre line.
  const double E = 1e4, r = 0.5, u = 0.4;
  Mixed s({polygon(square(0, 0, 1)), disk(0.3, 1 + u, r)}, E);
  s.eval();
  const double A = segment_area(r, u);
  const double req_sq = std::sqrt(4 / M_PI), lc = 2 * req_sq * r / (req_sq + r);
  const double f = E * A / lc;
  EXPECT_NEAR(s.table.overlap[0], A, kTol);
  EXPECT_NEAR(s.table.normal_force[0], f, 1e-12 * f);
  EXPECT_NEAR(-s.table.fxi[0], 0.0, 1e-12 * f);  // on the disk (j): straight up
  EXPECT_NEAR(-s.table.fyi[0], f, 1e-12 * f);
  // Through the disk's centre: no moment on the disk; on the square the push
  // at the centroid (x = 0.3), (c − x) × (−F) = −0.3 f.
  EXPECT_NEAR(s.table.tj[0], 0.0, 1e-12 * f);
  EXPECT_NEAR(s.table.ti[0], -0.3 * f, 1e-12 * f);
  // The same pair the other way round (disk 0, square 1): the opposite slots.
  Mixed t({disk(0.3, 1 + u, r), polygon(square(0, 0, 1))}, E);
  t.eval();
  EXPECT_NEAR(t.table.fxi[0], -s.table.fxi[0], 1e-12 * f);  // force on the disk, now i
  EXPECT_NEAR(t.table.fyi[0], -s.table.fyi[0], 1e-12 * f);
  EXPECT_NEAR(t.table.tj[0], s.table.ti[0], 1e-12 * f);
  // Energy: the flat-face integral (E / L_c) r³ f(θ) with cos θ = u / r.
  EXPECT_NEAR(s.law->energy(s.P(), s.table), E / lc * r * r * r * circle::segment_depth_integral(std::acos(u / r)),
              1e-12 * f);
}

TEST(MixedContacts, DiskDiskPairsUseTheLensAndEverythingBalances) {
  // Two disks and a triangle in mutual contact, moving and turning: forces sum
  // to zero, and so do the moments about the origin (x × F + τ over all).
  const double E = 1e4;
  Mixed s({disk(0, 0, 0.5), disk(0.9, 0.1, 0.45), polygon({{0.1, 0.3}, {1.2, 0.4}, {0.5, 1.3}})}, E, 5.0, 0.4, 50.0);
  auto& P = s.P();
  P.vx = {0.1, -0.2, 0.05};
  P.vy = {0.0, 0.1, -0.3};
  P.omega = {0.5, -1.0, 2.0};
  s.eval();
  // The disk–disk pair (0, 1): E A_lens / L_c along the centre line while not
  // moving (damping and friction off for the check: a second law).
  Mixed still({disk(0, 0, 0.5), disk(0.9, 0.1, 0.45)}, E);
  still.eval();
  ConvexOverlap lens;
  ASSERT_TRUE(circle::circle_circle(0, 0, 0.5, 0.9, 0.1, 0.45, lens));
  const double lc = 2 * 0.5 * 0.45 / 0.95, f = E * lens.area / lc, d = std::hypot(0.9, 0.1);
  EXPECT_NEAR(-still.table.fxi[0], f * 0.9 / d, 1e-12 * f);
  EXPECT_NEAR(-still.table.fyi[0], f * 0.1 / d, 1e-12 * f);
  EXPECT_NEAR(still.table.ti[0], 0.0, 1e-12 * f);  // the lens centroid is on the centre line
  // Balance in the moving, rubbing trio.
  std::vector<double> fx, fy, tq;
  s.gather(fx, fy, tq);
  double sx = 0, sy = 0, sm = 0, scale = 0;
  int touching = 0;
  for (std::size_t c = 0; c < s.table.size(); ++c) touching += s.table.overlap[c] > 0;
  for (std::size_t p = 0; p < 3; ++p) {
    sx += fx[p], sy += fy[p], sm += P.x[p] * fy[p] - P.y[p] * fx[p] + tq[p];
    scale = std::max(scale, std::hypot(fx[p], fy[p]));
  }
  EXPECT_EQ(touching, 3);
  EXPECT_NEAR(sx, 0.0, 1e-12 * scale);
  EXPECT_NEAR(sy, 0.0, 1e-12 * scale);
  EXPECT_NEAR(sm, 0.0, 1e-12 * scale);
  EXPECT_GT(std::fabs(tq[0]), 1e-3 * scale);  // friction turns the disks
}

TEST(MixedContacts, AllDisksAreRefusedWithAPointerToHertz) {
  fracdem::PluginCatalog catalog;
  fracdem::Params p("contacts[0] (polygon_overlap)");
  for (const char* k : {"E", "gamma_n", "mu", "gamma_t", "kt_ratio"}) p.set(k, 1.0);
  std::unique_ptr<fracdem::ContactLaw> law(
      dynamic_cast<fracdem::ContactLaw*>(catalog.get("contact", "polygon_overlap").descriptor->create(p)));
  fracdem::World w;
  w.particles.resize(2);
  try {
    law->init(w);
    FAIL() << "a scene of disks only accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("hertz_disk"), std::string::npos) << e.what();
  }
}

namespace {

// Velocity Verlet (kick, drift, kick; rotations alike) of a hand-built mixed
// world, without damping: returns the kinetic and the contact energy.
struct Verlet {
  Mixed& s;
  std::vector<double> fx, fy, tq;
  explicit Verlet(Mixed& m) : s(m) {
    s.eval();
    s.gather(fx, fy, tq);
  }
  void step(double dt) {
    auto& P = s.P();
    for (std::size_t p = 0; p < P.n; ++p) {
      P.vx[p] += 0.5 * dt * fx[p] / P.mass[p], P.vy[p] += 0.5 * dt * fy[p] / P.mass[p];
      P.omega[p] += 0.5 * dt * tq[p] / P.inertia[p];
      P.x[p] += dt * P.vx[p], P.y[p] += dt * P.vy[p], P.theta[p] += dt * P.omega[p];
    }
    s.eval(dt);
    s.gather(fx, fy, tq);
    for (std::size_t p = 0; p < P.n; ++p) {
      P.vx[p] += 0.5 * dt * fx[p] / P.mass[p], P.vy[p] += 0.5 * dt * fy[p] / P.mass[p];
      P.omega[p] += 0.5 * dt * tq[p] / P.inertia[p];
    }
  }
  double kinetic() const {
    const auto& P = s.world.particles;
    double e = 0;
    for (std::size_t p = 0; p < P.n; ++p)
      e += 0.5 * P.mass[p] * (P.vx[p] * P.vx[p] + P.vy[p] * P.vy[p]) + 0.5 * P.inertia[p] * P.omega[p] * P.omega[p];
    return e;
  }
  double potential() const { return s.law->energy(s.world.particles, s.table); }
};

}  // namespace

TEST(MixedContacts, UndampedFrictionlessDiskSquareCollisionConservesEnergy) {
  // A disk (r = 0.5, mass π/4) flies obliquely into the top face of a free
  // square (side 1, mass 1), off its centre line, so the square is set turning.
  // The disk meets the face only (never a corner): there F_n = E A(δ)/L_c along
  // the face normal through the disk's centre is the gradient of the flat-face
  // energy (E/L_c) r³ f(θ), rotation of the face included, so the exact motion
  // conserves kinetic + contact energy. Velocity Verlet conserves a shadow energy
  // within (ω Δt)²/4 of the contact energy (ω the contact's frequency); the force
  // grows as δ^(3/2) from touch, not smoothly, which leaves a residual after
  // the contact that shrinks as Δt^2.5 (as for Hertz, docs/physics.md). At
  // Δt = t_c/2000: ω Δt ≈ π/2000 → band 6e-7 of the contact energy; asserted:
  // |E(t) − E0| ≤ 2e-6 E0 throughout and the kinetic energy after the contact
  // within 1e-6 of E0 (measured below, printed).
  const double E = 1e4, r = 0.5, v0 = 1.0;
  Mixed s({polygon(square(0, 0, 0.5)), disk(0.2, 0.5 + r + 0.01, r)}, E);
  auto& P = s.P();
  P.vx[1] = 0.3 * v0, P.vy[1] = -v0;
  // Hertz-like duration: A ≈ (4/3) √(2r) δ^(3/2), so K = (E/L_c)(4/3)√(2r) in
  // F = K δ^(3/2); t_c = 2 · 1.4716 δ_max / v, δ_max = (5 m_eff v² / (4K))^(2/5).
  const double req = std::sqrt(1 / M_PI), lc = 2 * req * r / (req + r), meff = 1 * (M_PI / 4) / (1 + M_PI / 4);
  const double K = E / lc * 4.0 / 3.0 * std::sqrt(2 * r);
  const double dmax = std::pow(5 * meff * v0 * v0 / (4 * K), 0.4), tc = 2 * 1.4716 * dmax / v0;
  const double dt = tc / 2000;
  Verlet v(s);
  const double E0 = v.kinetic();
  double worst = 0, peak_pe = 0;
  bool touched = false;
  int n = 0;
  for (; n < 400000; ++n) {
    v.step(dt);
    const double pe = v.potential();
    worst = std::max(worst, std::fabs(v.kinetic() + pe - E0));
    peak_pe = std::max(peak_pe, pe);
    touched |= s.table.overlap[0] > 0;
    if (touched && s.table.overlap[0] == 0) break;
  }
  ASSERT_TRUE(touched);
  ASSERT_LT(n, 400000) << "the disk did not come off";
  const double after = v.kinetic();
  std::printf("disk-square collision: %d steps, peak contact energy %.3g E0, max |E - E0| %.3g E0, "
              "kinetic after %.3g E0 off\n", n, peak_pe / E0, worst / E0, (after - E0) / E0);
  EXPECT_GT(peak_pe, 0.1 * E0);  // a real collision: much of the energy went into the contact
  EXPECT_LE(worst, 2e-6 * E0);
  EXPECT_NEAR(after, E0, 1e-6 * E0);
  EXPECT_GT(std::fabs(P.omega[0]), 0.01);  // the square turns
  EXPECT_NEAR(P.omega[1], 0.0, 1e-9);     // the disk does not: frictionless, pushed through its centre
}

// ---- A mixed scene ------------------------------------------------------------------

namespace {
double weight(const fracdem::ParticleState& P) {
  double m = 0;
  for (std::size_t p = 0; p < P.n; ++p) m += P.mass[p];
  return 9.81 * m;
}
}  // namespace

TEST(MixedContacts, RandomPolygonsWithDisksSettleInABox) {
  // random_polygons with disk_fraction 0.3: disks and polygons in one scene,
  // polygon_overlap with damping, friction and the tangential spring, three
  // walls. After 0.2 s (20 000 steps) the pile has settled: disk–polygon pairs carry force,
  // every value is finite; the same scene without disk_fraction is all polygons.
  const std::string model = "model: {type: random_polygons, nx: 10, ny: 8, spacing: 0.01, density: 2500";
  const std::string rest =
      "contacts: [{type: polygon_overlap, E: 1.0e7, gamma_n: 2000, mu: 0.5, gamma_t: 2000, kt_ratio: 0.5}]\n"
      "walls:\n"
      "  - {type: half_plane, point: [0, 0], normal: [0, 1], E: 1.0e7, nu: 0, gamma_n: 2000, mu: 0.5, kt_ratio: 0.5}\n"
      "  - {type: half_plane, point: [0, 0], normal: [1, 0], E: 1.0e7, nu: 0, gamma_n: 2000}\n"
      "  - {type: half_plane, point: [0.1, 0], normal: [-1, 0], E: 1.0e7, nu: 0, gamma_n: 2000}\n"
      "neighbors: {skin: 1.0e-4}\ngravity: {g: [0, -9.81]}\n"
      "integrator: {type: velocity_verlet, dt: 1.0e-5}\nstop: {max_steps: 20000}\n";
  auto b = fracdem::test::build("fracdem: 1\nseed: 3\n" + model + ", disk_fraction: 0.3}\n" + rest);
  auto& P = b.world().particles;
  std::size_t disks = 0;
  for (std::size_t p = 0; p < P.n; ++p) disks += P.vertex_count(p) == 0;
  EXPECT_GT(disks, 10u);
  EXPECT_LT(disks, 40u);
  b.sim->prepare();
  for (int s = 0; s < 20000; ++s) b.sim->step();
  const auto& t = b.world().contacts;
  int mixed = 0;
  for (std::size_t c = 0; c < t.size(); ++c)
    if (t.normal_force[c] > 0 && ((P.vertex_count(t.i[c]) == 0) != (P.vertex_count(t.j[c]) == 0))) ++mixed;
  std::printf("mixed pile: %zu disks of %zu particles, %d disk-polygon pairs carrying force, floor %.4g N "
              "(weight %.4g N)\n", disks, P.n, mixed, -b.sim->wall_force(0).y, weight(P));
  EXPECT_GT(mixed, 10) << "disk–polygon pairs carrying force";
  for (std::size_t p = 0; p < P.n; ++p) ASSERT_TRUE(std::isfinite(P.x[p]) && std::isfinite(P.y[p]));
  // Still settling: the floor's load swings about the pile's weight (measured 1.3 % above it).
  EXPECT_NEAR(-b.sim->wall_force(0).y, weight(P), 0.1 * weight(P));

  auto plain = fracdem::test::build("fracdem: 1\nseed: 3\n" + model + "}\n" + rest);
  auto zero = fracdem::test::build("fracdem: 1\nseed: 3\n" + model + ", disk_fraction: 0}\n" + rest);
  const auto& A = plain.world().particles;
  const auto& Z = zero.world().particles;
  for (std::size_t p = 0; p < A.n; ++p) ASSERT_GE(A.vertex_count(p), 3u);
  EXPECT_EQ(A.vertex_x, Z.vertex_x);
  EXPECT_EQ(A.x, Z.x);
  // The disks are the cells' inscribed disks about their centroids: each one
  // lies where the polygon of the plain scene was, inside it.
  for (std::size_t p = 0; p < P.n; ++p) {
    if (P.vertex_count(p) != 0) continue;
    EXPECT_DOUBLE_EQ(P.x0[p], A.x0[p]);
    EXPECT_DOUBLE_EQ(P.y0[p], A.y0[p]);
    EXPECT_LT(P.radius[p], A.radius[p]);
  }
}
