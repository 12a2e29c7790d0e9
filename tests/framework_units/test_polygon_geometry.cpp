// fracdem/polygon.hpp: area, centroid and polar moment of a unit square, a right
// triangle and a regular hexagon against hand values (also far from the origin);
// set_polygon stores counter-clockwise vertices about the centroid with mass ρA
// and inertia ρJ, reverses clockwise input, refuses non-convex input naming the
// vertex, too few vertices, and polygons out of order; disks between polygons
// keep empty vertex ranges.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/polygon.hpp"

namespace {

using fracdem::Vec2;
const double kSqrt3 = std::sqrt(3.0);

fracdem::PolygonGeometry geometry(const std::vector<Vec2>& v) { return fracdem::polygon_geometry(v.data(), v.size()); }

std::vector<Vec2> shifted(std::vector<Vec2> v, double dx, double dy) {
  for (auto& q : v) q.x += dx, q.y += dy;
  return v;
}

std::vector<Vec2> hexagon(double side, double cx, double cy) {
  std::vector<Vec2> v;
  for (int k = 0; k < 6; ++k) {
    const double a = k * 3.14159265358979323846 / 3;
    v.push_back(Vec2{cx + side * std::cos(a), cy + side * std::sin(a)});
  }
  return v;
}

fracdem::ParticleState polygon_state(std::size_t n) {
  fracdem::ParticleState s;
  s.has_polygons = s.has_rotations = true;
  s.resize(n);
  return s;
}

std::string error_of(fracdem::ParticleState& s, std::size_t p, const std::vector<Vec2>& v) {
  try {
    fracdem::set_polygon(s, p, v, 1.0);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(PolygonGeometry, UnitSquare) {
  const std::vector<Vec2> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (double off : {0.0, 1.0e6}) {
    const auto g = geometry(shifted(sq, off, -off));
    EXPECT_NEAR(g.area, 1.0, 1e-15 * (1 + off));
    EXPECT_NEAR(g.cx, off + 0.5, 1e-15 * (1 + off));
    EXPECT_NEAR(g.cy, -off + 0.5, 1e-15 * (1 + off));
    EXPECT_NEAR(g.polar_moment, 1.0 / 6.0, 1e-12) << "offset " << off;  // (a⁴/12) · 2
    EXPECT_NEAR(g.circumradius, std::sqrt(0.5), 1e-9);
  }
}

TEST(PolygonGeometry, RightTriangle) {
  // Legs a = 3 along x, b = 2 along y: A = ab/2, c = (a/3, b/3),
  // J_c = I_x + I_y = a b³/36 + b a³/36 = A (a² + b²)/18.
  const double a = 3, b = 2, A = a * b / 2;
  const auto g = geometry({{0, 0}, {a, 0}, {0, b}});
  EXPECT_DOUBLE_EQ(g.area, A);
  EXPECT_DOUBLE_EQ(g.cx, a / 3);
  EXPECT_DOUBLE_EQ(g.cy, b / 3);
  EXPECT_NEAR(g.polar_moment, A * (a * a + b * b) / 18, 1e-14);
  EXPECT_NEAR(g.circumradius, std::hypot(2 * a / 3, b / 3), 1e-14);  // the vertex (a, 0)
}

TEST(PolygonGeometry, RegularHexagon) {
  // Side L: A = (3√3/2) L², J_c = (5√3/8) L⁴, circumradius L.
  const double L = 2;
  const auto g = geometry(hexagon(L, 5, -3));
  EXPECT_NEAR(g.area, 1.5 * kSqrt3 * L * L, 1e-13);
  EXPECT_NEAR(g.cx, 5, 1e-14);
  EXPECT_NEAR(g.cy, -3, 1e-14);
  EXPECT_NEAR(g.polar_moment, 5 * kSqrt3 / 8 * std::pow(L, 4), 1e-12);
  EXPECT_NEAR(g.circumradius, L, 1e-14);
}

TEST(PolygonGeometry, ClockwiseHasNegativeArea) {
  const auto g = geometry({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_DOUBLE_EQ(g.area, -1.0);
  EXPECT_NEAR(g.polar_moment, 1.0 / 6.0, 1e-15);  // unsigned
  EXPECT_DOUBLE_EQ(g.cx, 0.5);
}

TEST(SetPolygon, StoresTheHexagonAboutItsCentroid) {
  auto s = polygon_state(1);
  const double L = 0.5, rho = 4;
  fracdem::set_polygon(s, 0, hexagon(L, 1, 2), rho);
  EXPECT_EQ(s.vertex_count(0), 6u);
  EXPECT_NEAR(s.x[0], 1, 1e-15);
  EXPECT_NEAR(s.y[0], 2, 1e-15);
  EXPECT_EQ(s.theta[0], 0.0);
  EXPECT_NEAR(s.mass[0], rho * 1.5 * kSqrt3 * L * L, 1e-14);
  EXPECT_NEAR(s.inertia[0], rho * 5 * kSqrt3 / 8 * std::pow(L, 4), 1e-14);
  EXPECT_NEAR(s.radius[0], L, 1e-15);
  EXPECT_NEAR(s.vertex_x[0], L, 1e-15);  // body coordinates: relative to the centroid
  EXPECT_NEAR(s.vertex_y[0], 0, 1e-15);
}

TEST(SetPolygon, ReversesClockwiseInput) {
  auto s = polygon_state(1);
  const std::vector<Vec2> cw{{0, 0}, {0, 2}, {1, 2}, {1, 0}};  // clockwise rectangle 1 × 2
  fracdem::set_polygon(s, 0, cw, 3.0);
  ASSERT_EQ(s.vertex_count(0), 4u);
  std::vector<Vec2> stored;
  for (int k = 0; k < 4; ++k) stored.push_back(Vec2{s.vertex_x[k], s.vertex_y[k]});
  EXPECT_DOUBLE_EQ(geometry(stored).area, 2.0);
  // The input in reverse order, relative to the centroid (0.5, 1).
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(stored[k].x, cw[3 - k].x - 0.5) << k;
    EXPECT_DOUBLE_EQ(stored[k].y, cw[3 - k].y - 1.0) << k;
  }
  EXPECT_DOUBLE_EQ(s.mass[0], 6.0);
  EXPECT_NEAR(s.inertia[0], 3.0 * 2.0 * (1 + 4) / 12, 1e-14);  // ρ A (a² + b²)/12
}

TEST(SetPolygon, RefusesNonConvexNamingTheVertex) {
  auto s = polygon_state(1);
  // A square with a notch: the turn at vertex 3, (1, 0.5), is clockwise.
  const std::string e = error_of(s, 0, {{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}});
  EXPECT_NE(e.find("polygon particle 0"), std::string::npos) << e;
  EXPECT_NE(e.find("not convex"), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 3"), std::string::npos) << e;
  // The same notch given clockwise is reversed first: the same vertex list, the same vertex.
  const std::string r = error_of(s, 0, {{0, 2}, {1, 0.5}, {2, 2}, {2, 0}, {0, 0}});
  EXPECT_NE(r.find("vertex 3"), std::string::npos) << r;
}

TEST(SetPolygon, RefusesDegenerateAndOutOfOrder) {
  auto s = polygon_state(3);
  EXPECT_NE(error_of(s, 0, {{0, 0}, {1, 0}}).find("at least 3 vertices"), std::string::npos);
  EXPECT_NE(error_of(s, 0, {{0, 0}, {1, 0}, {2, 0}}).find("zero"), std::string::npos);
  fracdem::set_polygon(s, 0, {{0, 0}, {1, 0}, {0, 1}}, 1.0);
  EXPECT_NE(error_of(s, 0, {{0, 0}, {1, 0}, {0, 1}}).find("particle order"), std::string::npos);
  fracdem::ParticleState disks;
  disks.resize(1);
  EXPECT_NE(error_of(disks, 0, {{0, 0}, {1, 0}, {0, 1}}).find("has_polygons"), std::string::npos);
}

TEST(SetPolygon, DisksBetweenPolygonsHaveNoVertices) {
  auto s = polygon_state(4);
  fracdem::set_polygon(s, 0, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1.0);
  // Particle 1 stays a disk.
  fracdem::set_polygon(s, 2, {{5, 0}, {6, 0}, {5, 1}}, 1.0);
  EXPECT_EQ(s.vertex_count(0), 4u);
  EXPECT_EQ(s.vertex_count(1), 0u);
  EXPECT_EQ(s.vertex_count(2), 3u);
  EXPECT_EQ(s.vertex_offset[2], 4u);
  EXPECT_EQ(s.vertex_offset[3], 7u);
  EXPECT_EQ(s.vertex_x.size(), 7u);
}

}  // namespace
