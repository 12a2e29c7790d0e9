#pragma once
// Geometry of convex polygon particles (docs/physics.md "Polygon particles"): area,
// centroid and polar moment from the vertices by the shoelace sums, and the compact
// storage in ParticleState.
//
// With a_k = x_k y_{k+1} − x_{k+1} y_k over the edges of a counter-clockwise polygon:
//   A   = ½ Σ a_k
//   c   = (1 / 6A) Σ a_k (p_k + p_{k+1})
//   J_o = (1/12) Σ a_k (x_k² + x_k x_{k+1} + x_{k+1}² + y_k² + y_k y_{k+1} + y_{k+1}²)
//   J_c = J_o − A |c|²   (parallel axis theorem)
// The sums run in coordinates relative to the vertex mean, so a small polygon far
// from the origin loses no digits. Plane model of unit thickness: m = ρ A, I = ρ J_c.

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/schema.hpp"
#include "fracdem/state.hpp"

namespace fracdem {

struct PolygonGeometry {
  double area = 0;          // signed: > 0 counter-clockwise
  double cx = 0, cy = 0;    // centroid
  double polar_moment = 0;  // ∫ |r − c|² dA, about the centroid (unsigned)
  double circumradius = 0;  // largest distance of a vertex from the centroid
};

inline PolygonGeometry polygon_geometry(const Vec2* v, std::size_t n) {
  PolygonGeometry g;
  if (n < 3) return g;
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) mx += v[k].x, my += v[k].y;
  mx /= static_cast<double>(n), my /= static_cast<double>(n);
  double a2 = 0, sx = 0, sy = 0, j12 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x0 = v[k].x - mx, y0 = v[k].y - my;
    const double x1 = v[(k + 1) % n].x - mx, y1 = v[(k + 1) % n].y - my;
    const double a = x0 * y1 - x1 * y0;
    a2 += a;
    sx += a * (x0 + x1);
    sy += a * (y0 + y1);
    j12 += a * (x0 * x0 + x0 * x1 + x1 * x1 + y0 * y0 + y0 * y1 + y1 * y1);
  }
  g.area = 0.5 * a2;
  if (g.area == 0) return g;
  const double cx = sx / (3.0 * a2), cy = sy / (3.0 * a2);  // relative to the vertex mean
  g.cx = mx + cx, g.cy = my + cy;
  g.polar_moment = std::fabs(j12 / 12.0 - g.area * (cx * cx + cy * cy));
  for (std::size_t k = 0; k < n; ++k)
    g.circumradius = std::max(g.circumradius, std::hypot(v[k].x - g.cx, v[k].y - g.cy));
  return g;
}

// Makes particle p the convex polygon with these world vertices (either
// orientation; stored counter-clockwise), density ρ per unit area: position =
// centroid, θ = 0, mass = ρA, inertia = ρJ_c, radius = circumradius. Particles
// must be set in order 0, 1, 2, … since the vertices are appended; particles
// left out are disks (the kernel completes the offsets of trailing ones). The
// state must have been resized with has_polygons and has_rotations set.
inline void set_polygon(ParticleState& s, std::size_t p, std::vector<Vec2> v, double density) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("polygon particle " + std::to_string(p) + ": " + why);
  };
  if (!s.has_polygons || !s.has_rotations) fail("the state needs has_polygons and has_rotations before resize()");
  // Disks set between polygons leave zero offsets behind: carry the count forward.
  for (std::size_t q = p; q > 0 && s.vertex_offset[q] < s.vertex_offset[q - 1]; --q)
    s.vertex_offset[q] = s.vertex_offset[q - 1];
  if (s.vertex_x.size() != s.vertex_offset[p]) fail("polygons must be set in particle order");
  if (v.size() < 3) fail("needs at least 3 vertices, got " + std::to_string(v.size()));
  PolygonGeometry g = polygon_geometry(v.data(), v.size());
  if (!(std::fabs(g.area) > 0) || !std::isfinite(g.area)) fail("has zero or non-finite area");
  if (g.area < 0) {
    std::vector<Vec2> r(v.rbegin(), v.rend());
    v.swap(r);
    g.area = -g.area;
  }
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 &a = v[k], &b = v[(k + 1) % n], &c = v[(k + 2) % n];
    if ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) < 0)
      fail("is not convex (turns clockwise at vertex " + std::to_string((k + 1) % n) + ")");
  }
  s.x[p] = g.cx, s.y[p] = g.cy;
  s.theta[p] = 0;
  s.mass[p] = density * g.area;
  s.inertia[p] = density * g.polar_moment;
  s.radius[p] = g.circumradius;
  for (const Vec2& q : v) s.vertex_x.push_back(q.x - g.cx), s.vertex_y.push_back(q.y - g.cy);
  s.vertex_offset[p + 1] = static_cast<std::uint32_t>(s.vertex_x.size());
}

}  // namespace fracdem
