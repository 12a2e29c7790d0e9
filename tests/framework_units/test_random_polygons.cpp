// Generator random_polygons (models/random_polygons): with shrink 1 the cells
// tile the site rectangle (areas sum to nx ny s²) and each is the Voronoi cell
// of its site (every vertex is at least as close to its own site as to any other,
// checked against all sites, recomputed from the documented formula), also where
// cells three columns apart are neighbours (jitter 1); every
// polygon is convex and counter-clockwise; shrunk polygons do not overlap (exact
// separating-axis test on every pair whose bounding circles meet); mass, inertia
// and radius follow from the geometry, the square cells of jitter 0 have the
// analytic inertia ρ a⁴/6; the position is the centroid; the same seed gives the
// same polygons on 1 and 2 threads, another seed others; bad parameters are
// reported with their key.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fracdem/polygon.hpp"
#include "fracdem/random.hpp"
#include "harness.hpp"

namespace {

using fracdem::Vec2;
using fracdem::test::num;

// initial_velocity with omega asks for rotations, so the kernel keeps the inertia column.
std::string scene(const std::string& model, int seed = 5) {
  return "fracdem: 1\nseed: " + std::to_string(seed) + "\nmodel: {type: random_polygons, " + model +
         "}\n"
         "integrator: {type: velocity_verlet, dt: 1.0e-4}\n"
         "loading: [{type: initial_velocity, group: {all: true}, v: [0, 0], omega: 1.0e-9}]\n"
         "stop: {max_steps: 1}\n";
}

// World vertices of polygon p.
std::vector<Vec2> world_vertices(const fracdem::ParticleState& P, std::size_t p) {
  std::vector<Vec2> v;
  const double c = std::cos(P.theta[p]), s = std::sin(P.theta[p]);
  for (std::uint32_t k = P.vertex_offset[p]; k < P.vertex_offset[p + 1]; ++k)
    v.push_back(Vec2{P.x[p] + c * P.vertex_x[k] - s * P.vertex_y[k], P.y[p] + s * P.vertex_x[k] + c * P.vertex_y[k]});
  return v;
}

std::vector<Vec2> body_vertices(const fracdem::ParticleState& P, std::size_t p) {
  std::vector<Vec2> v;
  for (std::uint32_t k = P.vertex_offset[p]; k < P.vertex_offset[p + 1]; ++k)
    v.push_back(Vec2{P.vertex_x[k], P.vertex_y[k]});
  return v;
}

// Largest gap between the projections of a and b on the edge normals of both:
// > 0 means separated (exact for convex polygons: the separating axis theorem).
double separation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double best = -1e300;
  for (const auto* poly : {&a, &b}) {
    const std::size_t n = poly->size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 e{(*poly)[(k + 1) % n].x - (*poly)[k].x, (*poly)[(k + 1) % n].y - (*poly)[k].y};
      const double len = std::hypot(e.x, e.y);
      const double nx = e.y / len, ny = -e.x / len;  // outward normal of a CCW polygon
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const Vec2& v : a) amin = std::min(amin, nx * v.x + ny * v.y), amax = std::max(amax, nx * v.x + ny * v.y);
      for (const Vec2& v : b) bmin = std::min(bmin, nx * v.x + ny * v.y), bmax = std::max(bmax, nx * v.x + ny * v.y);
      best = std::max(best, std::max(bmin - amax, amin - bmax));
    }
  }
  return best;
}

// The sites as the generator's header documents them.
std::vector<Vec2> sites(std::uint64_t seed, int nx, int ny, double s, double jitter) {
  std::vector<Vec2> v;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t p = static_cast<std::size_t>(j * nx + i);
      v.push_back(Vec2{(i + 0.5) * s + 0.5 * jitter * s * (2 * fracdem::uniform01(seed, p, 0) - 1),
                       (j + 0.5) * s + 0.5 * jitter * s * (2 * fracdem::uniform01(seed, p, 1) - 1)});
    }
  return v;
}

// With shrink 1: the cells lie in the site rectangle, each vertex is at least as close
// to its own site as to any other site (a subset of the Voronoi cell), and the areas
// add up to the rectangle (so the cells are the Voronoi cells and tile it).
void expect_voronoi_tiling(std::uint64_t seed, int nx, int ny, double s, double jitter) {
  auto b = fracdem::test::build(scene("nx: " + std::to_string(nx) + ", ny: " + std::to_string(ny) + ", spacing: " +
                                          num(s) + ", density: 2, shrink: 1, jitter: " + num(jitter),
                                      static_cast<int>(seed)));
  const auto& P = b.world().particles;
  ASSERT_EQ(P.n, static_cast<std::size_t>(nx * ny));
  ASSERT_TRUE(P.has_polygons);
  EXPECT_EQ(b.world().bonds.size(), 0u);
  EXPECT_DOUBLE_EQ(b.world().section_x, ny * s);
  EXPECT_DOUBLE_EQ(b.world().section_y, nx * s);
  const auto site = sites(seed, nx, ny, s, jitter);
  double area = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    const auto v = world_vertices(P, p);
    ASSERT_GE(v.size(), 3u);
    area += fracdem::polygon_geometry(v.data(), v.size()).area;
    for (const Vec2& q : v) {
      ASSERT_GE(q.x, -1e-12);
      ASSERT_LE(q.x, nx * s + 1e-12);
      ASSERT_GE(q.y, -1e-12);
      ASSERT_LE(q.y, ny * s + 1e-12);
      const double own = std::hypot(q.x - site[p].x, q.y - site[p].y);
      for (std::size_t o = 0; o < site.size(); ++o)
        ASSERT_GE(std::hypot(q.x - site[o].x, q.y - site[o].y), own - 1e-12 * s)
            << "seed " << seed << ", jitter " << jitter << ": a vertex of polygon " << p << " is closer to site " << o;
    }
  }
  EXPECT_NEAR(area, nx * ny * s * s, 1e-12 * nx * ny * s * s) << "seed " << seed << ", jitter " << jitter;
}

TEST(RandomPolygons, ShrinkOneTilesTheRectangleWithVoronoiCells) {
  for (double jitter : {0.0, 0.3, 0.8, 1.0}) expect_voronoi_tiling(5, 23, 14, 0.7, jitter);
}

TEST(RandomPolygons, CellsThreeColumnsApartCanBeNeighboursNearJitterOne) {
  // Seed 41, 24 × 16, jitter 1: the sites of cells (10, 0) and (7, 1) share a Voronoi
  // edge, so clipping by two rings of cells only would leave both polygons too large
  // (the generator's header explains why and how it stops exactly).
  expect_voronoi_tiling(41, 24, 16, 1.0, 1.0);
  auto b = fracdem::test::build(scene("nx: 24, ny: 16, spacing: 1, density: 1, shrink: 1, jitter: 1", 41));
  const auto a = world_vertices(b.world().particles, 10), c = world_vertices(b.world().particles, 31);
  int shared = 0;
  for (const Vec2& u : a)
    for (const Vec2& w : c) shared += std::hypot(u.x - w.x, u.y - w.y) < 1e-12;
  EXPECT_EQ(shared, 2) << "polygons 10 and 31 share an edge";
}

TEST(RandomPolygons, ConvexCounterClockwiseAtTheirCentroid) {
  auto b = fracdem::test::build(scene("nx: 30, ny: 20, spacing: 1.5, density: 3, jitter: 1"));
  const auto& P = b.world().particles;
  std::size_t vertices = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    const auto v = body_vertices(P, p);
    const std::size_t n = v.size();
    vertices += n;
    ASSERT_GE(n, 3u);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 &a = v[k], &c = v[(k + 1) % n], &d = v[(k + 2) % n];
      ASSERT_GT((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x), 0.0) << "polygon " << p << " vertex " << k + 1;
    }
    const auto g = fracdem::polygon_geometry(v.data(), n);
    EXPECT_GT(g.area, 0.0);
    EXPECT_NEAR(g.cx, 0.0, 1e-12 * 1.5) << p;  // body coordinates are relative to the centroid
    EXPECT_NEAR(g.cy, 0.0, 1e-12 * 1.5) << p;
    const auto w = world_vertices(P, p);
    const auto gw = fracdem::polygon_geometry(w.data(), n);
    EXPECT_NEAR(gw.cx, P.x[p], 1e-12 * 45) << p;
    EXPECT_NEAR(gw.cy, P.y[p], 1e-12 * 45) << p;
    EXPECT_EQ(P.theta[p], 0.0);
    double rmax = 0;
    for (const Vec2& q : v) rmax = std::max(rmax, std::hypot(q.x, q.y));
    EXPECT_DOUBLE_EQ(P.radius[p], rmax);
    EXPECT_EQ(P.group[p], 0u);
  }
  // Random Voronoi cells have six vertices on average (Euler), fewer at the border.
  EXPECT_GT(static_cast<double>(vertices) / P.n, 5.0);
  EXPECT_LT(static_cast<double>(vertices) / P.n, 6.0);
}

TEST(RandomPolygons, ShrunkPolygonsDoNotOverlap) {
  for (double shrink : {0.9, 0.999}) {
    for (double jitter : {0.0, 0.8, 1.0}) {
      auto b = fracdem::test::build(scene("nx: 25, ny: 16, spacing: 1.0, density: 1, jitter: " + num(jitter) +
                                          ", shrink: " + num(shrink)));
      const auto& P = b.world().particles;
      std::vector<std::vector<Vec2>> w;
      for (std::size_t p = 0; p < P.n; ++p) w.push_back(world_vertices(P, p));
      std::size_t checked = 0;
      for (std::size_t p = 0; p < P.n; ++p)
        for (std::size_t q = p + 1; q < P.n; ++q) {
          if (std::hypot(P.x[q] - P.x[p], P.y[q] - P.y[p]) >= P.radius[p] + P.radius[q]) continue;
          ++checked;
          ASSERT_GT(separation(w[p], w[q]), 0.0) << "polygons " << p << " and " << q << " overlap, shrink " << shrink;
        }
      EXPECT_GT(checked, P.n) << "the bounding circles of neighbours must meet";
    }
  }
}

TEST(RandomPolygons, MassInertiaFromTheGeometry) {
  auto b = fracdem::test::build(scene("nx: 12, ny: 9, spacing: 0.25, density: 7.5, jitter: 0.9, shrink: 0.8"));
  const auto& P = b.world().particles;
  for (std::size_t p = 0; p < P.n; ++p) {
    const auto v = body_vertices(P, p);
    const auto g = fracdem::polygon_geometry(v.data(), v.size());
    EXPECT_NEAR(P.mass[p], 7.5 * g.area, 1e-12 * P.mass[p]) << p;
    EXPECT_NEAR(P.inertia[p], 7.5 * g.polar_moment, 1e-12 * P.inertia[p]) << p;
  }
}

TEST(RandomPolygons, SquareCellsAtJitterZero) {
  const double s = 0.4, rho = 2.5, shrink = 0.85, a = s * shrink;
  auto b = fracdem::test::build(scene("nx: 9, ny: 6, spacing: 0.4, density: 2.5, jitter: 0, shrink: 0.85"));
  const auto& P = b.world().particles;
  for (std::size_t p = 0; p < P.n; ++p) {
    ASSERT_EQ(P.vertex_count(p), 4u) << p;
    EXPECT_NEAR(P.x[p], (p % 9 + 0.5) * s, 1e-14);
    EXPECT_NEAR(P.y[p], (p / 9 + 0.5) * s, 1e-14);
    EXPECT_NEAR(P.mass[p], rho * a * a, 1e-13 * rho * a * a);
    EXPECT_NEAR(P.inertia[p], rho * std::pow(s, 4) / 6 * std::pow(shrink, 4), 1e-12 * rho * std::pow(a, 4) / 6) << p;
    EXPECT_NEAR(P.radius[p], a / std::sqrt(2.0), 1e-14);
    for (const Vec2& q : body_vertices(P, p)) {
      EXPECT_NEAR(std::fabs(q.x), a / 2, 1e-14);
      EXPECT_NEAR(std::fabs(q.y), a / 2, 1e-14);
    }
  }
}

TEST(RandomPolygons, SameSeedSamePolygonsOnAnyThreadCountOtherSeedOthers) {
  const std::string m = "nx: 70, ny: 65, spacing: 1.0, density: 1, jitter: 0.7";  // > kParallelGrain particles
  auto a = fracdem::test::build(scene(m));
  omp_set_num_threads(2);
  auto b = fracdem::test::build(scene(m));
  omp_set_num_threads(1);
  auto c = fracdem::test::build(scene(m, 6));
  const auto &A = a.world().particles, &B = b.world().particles, &C = c.world().particles;
  EXPECT_EQ(A.x, B.x);
  EXPECT_EQ(A.y, B.y);
  EXPECT_EQ(A.vertex_offset, B.vertex_offset);
  EXPECT_EQ(A.vertex_x, B.vertex_x);
  EXPECT_EQ(A.vertex_y, B.vertex_y);
  EXPECT_EQ(A.inertia, B.inertia);
  EXPECT_NE(A.x, C.x);
  EXPECT_NE(A.vertex_x, C.vertex_x);
}

TEST(RandomPolygons, BadParametersNameTheKey) {
  auto message = [](const std::string& model) {
    try {
      fracdem::test::build(scene(model));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base = "nx: 4, ny: 3, spacing: 1.0, density: 1, ";
  EXPECT_NE(message(base + "shrink: 0").find("model.shrink"), std::string::npos) << message(base + "shrink: 0");
  EXPECT_NE(message(base + "shrink: 1.1").find("model.shrink"), std::string::npos);
  EXPECT_NE(message(base + "jitter: 1.01").find("model.jitter"), std::string::npos) << message(base + "jitter: 1.01");
  EXPECT_NE(message(base + "jitter: -0.1").find("model.jitter"), std::string::npos);
  EXPECT_NE(message("nx: 4, ny: 3, spacing: 0, density: 1").find("model.spacing"), std::string::npos);
  EXPECT_NE(message("nx: 4, ny: 3, spacing: 1").find("density"), std::string::npos);
}

TEST(RandomPolygons, OneCellIsTheRectangle) {
  auto b = fracdem::test::build(scene("nx: 1, ny: 1, spacing: 2.0, density: 1, shrink: 1"));
  const auto& P = b.world().particles;
  ASSERT_EQ(P.n, 1u);
  ASSERT_EQ(P.vertex_count(0), 4u);
  EXPECT_DOUBLE_EQ(P.x[0], 1.0);
  EXPECT_DOUBLE_EQ(P.mass[0], 4.0);
}

}  // namespace
