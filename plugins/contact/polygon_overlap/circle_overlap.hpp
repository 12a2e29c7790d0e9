#pragma once
// Overlap of a disk with a convex polygon, and of two disks, for polygon_overlap
// in scenes that mix disks and polygons (docs/physics.md "Disks among polygons").
// The result is a fracdem::ConvexOverlap, as for two polygons, so that the
// plugin applies one law to every pair: area A, centroid c (where the force
// acts), the boundary crossings and the contact line through them.
//
// Circle ∩ convex polygon, exactly. Walking the polygon's edges, each vertex is
// inside the circle (|p − x0| < r) or not, and each edge that meets the open disk
// gives its entry and exit points, the roots of |a + s (b − a) − x0| = r. They,
// with the vertices inside, make the ring of the overlap's boundary in
// counter-clockwise order; consecutive ring points are joined either along a
// polygon edge or along the circle (exit to next entry, counter-clockwise). The
// region is the convex polygon of the ring (shoelace about its first point, so
// that a small region loses no digits) plus one circular segment per arc:
// area (r²/2)(φ − sin φ) for the arc angle φ, first moment (2/3) h³ along the
// arc's mid-direction for the half chord h. φ − sin φ is summed as a series for
// small φ, where the difference would cancel: a shallow contact keeps its
// relative precision. Special cases: no edge meets the disk and the centre is
// inside the polygon: the whole disk; neither: no overlap (false).
// The crossings are the entry and exit points; the contact line runs through the
// two farthest apart, as for polygons (fracdem/convex_overlap.hpp). A circle over
// a flat face gets the face's chord, so n is the face normal and c lies on the
// normal through the disk's centre.
//
// Circle ∩ circle (the lens): with δ = r0 + r1 − d > 0, the chord at distance
// a = (d² + r0² − r1²)/(2d) from x0 of half length h (h² = (r0 − a)(r0 + a),
// r0 − a = δ (r1 + d − r0)/(2d), no cancellation), the two segments of half
// angles θ0 = atan2(h, a), θ1 = atan2(h, d − a); the centroid lies on the centre
// line at d A1/A from x0 (the segments' first moments (2/3) h³ cancel). One disk
// inside the other: the smaller disk, no crossings.
//
// Standard library only, no allocation; in namespace fracdem::circle_overlap.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fracdem/convex_overlap.hpp"

namespace fracdem::circle_overlap {

inline constexpr double kPi = 3.14159265358979323846;

// x − sin x; below 1 as its series x³/3! − x⁵/5! + …, ten terms (the eleventh is
// under 1e-19 of the sum), so a small angle keeps its relative precision.
inline double x_minus_sin(double x) {
  if (!(std::fabs(x) < 1.0)) return x - std::sin(x);
  const double x2 = x * x;
  double term = x * x2 / 6.0, sum = term;
  for (int k = 4; k <= 22; k += 2) {
    term *= -x2 / (k * (k + 1));
    sum += term;
  }
  return sum;
}

// ∫₀^θ (t − sin t cos t) sin t dt = sin θ − sin³θ / 3 − θ cos θ: r³ times this is
// ∫ A_seg dδ, the integral of the area of a circular segment over its depth
// δ = r (1 − cos θ) (θ the half angle of its arc). Below θ = 1 as its series
// Σ_{n≥2} (−1)^n (3/4 + 3^(2n+1)/12 − (2n+1)) θ^(2n+1)/(2n+1)!  (the terms of
// n = 0 and 1 vanish), 2θ⁵/15 to leading order; sixteen terms reach 1e-17.
inline double segment_depth_integral(double theta) {
  if (!(theta < 1.0)) return std::sin(theta) - std::pow(std::sin(theta), 3) / 3.0 - theta * std::cos(theta);
  const double t2 = theta * theta;
  double a = theta * t2 * t2 / 120.0;          // θ^(2n+1)/(2n+1)!, n = 2
  double b = 243.0 * a;                        // (3θ)^(2n+1)/(2n+1)!
  double sum = 0, sign = 1;
  for (int n = 2; n <= 17; ++n) {
    sum += sign * (0.75 * a + b / 12.0 - (2 * n + 1) * a);
    const double f = 1.0 / ((2 * n + 2) * (2 * n + 3));
    a *= t2 * f;
    b *= 9.0 * t2 * f;
    sign = -sign;
  }
  return sum;
}

// The two crossings farthest apart define the contact line (p1, p2, line_length).
inline void contact_line(const double* qx, const double* qy, int nc, ConvexOverlap& o) {
  o.crossings = nc;
  o.line_length = 0;
  if (nc < 2) return;
  int best_a = 0, best_b = 1;
  double best = -1;
  for (int u = 0; u < nc; ++u)
    for (int w = u + 1; w < nc; ++w) {
      const double dx = qx[w] - qx[u], dy = qy[w] - qy[u];
      const double d2 = dx * dx + dy * dy;
      if (d2 > best) best = d2, best_a = u, best_b = w;
    }
  o.p1x = qx[best_a], o.p1y = qy[best_a];
  o.p2x = qx[best_b], o.p2y = qy[best_b];
  o.line_length = std::sqrt(best);
}

// Disk (centre (x0, y0), radius r) ∩ counter-clockwise convex polygon (world
// vertices, 3 ≤ n ≤ kMaxPolygonVertices). Fills area, centroid, crossings and
// the contact line; the normal is left to fracdem::orient_contact_normal(). False, with area 0, when
// the interiors do not overlap.
inline bool circle_polygon(double x0, double y0, double r, const double* px, const double* py, std::size_t n,
                           ConvexOverlap& o) {
  o = ConvexOverlap{};
  if (n < 3 || n > kMaxPolygonVertices || !(r > 0)) return false;
  const double r2 = r * r;
  // The ring, relative to the circle's centre: point, reached along the circle
  // (an entry) or along an edge, and the edge it lies on.
  constexpr std::size_t kRing = 2 * kMaxPolygonVertices;
  double ux[kRing], uy[kRing];
  bool by_arc[kRing];
  std::size_t edge_of[kRing];
  std::size_t m = 0;
  bool centre_inside = true;  // left of every edge
  const auto push = [&](double x, double y, bool arc, std::size_t e) {
    ux[m] = x, uy[m] = y, by_arc[m] = arc, edge_of[m] = e, ++m;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = k + 1 == n ? 0 : k + 1;
    const double ax = px[k] - x0, ay = py[k] - y0, bx = px[k1] - x0, by = py[k1] - y0;
    const double ex = bx - ax, ey = by - ay;
    if (!(ey * ax - ex * ay > 0)) centre_inside = false;
    const double qc = ax * ax + ay * ay - r2;  // < 0: a inside
    const bool ain = qc < 0, bin = bx * bx + by * by < r2;
    if (ain) push(ax, ay, false, k);
    if (ain && bin) continue;  // the disk is convex: the whole edge is inside
    const double qa = ex * ex + ey * ey, qb = ax * ex + ay * ey;
    if (!(qa > 0)) continue;
    // The discriminant qb² − qa qc = qa r² − (a × e)² (Lagrange's identity), as a
    // product: for a shallow contact the difference qb² − qa qc would cancel to
    // the digits of the depth, here only the inherent r − distance does.
    const double se = std::sqrt(qa), cr = std::fabs(ax * ey - ay * ex);
    const double disc = (se * r - cr) * (se * r + cr);
    const double sq = std::sqrt(std::max(disc, 0.0));
    if (ain) {  // leaves through the larger root
      const double s = std::clamp((-qb + sq) / qa, 0.0, 1.0);
      push(ax + s * ex, ay + s * ey, false, k);
    } else if (bin) {  // enters through the smaller root
      const double s = std::clamp((-qb - sq) / qa, 0.0, 1.0);
      push(ax + s * ex, ay + s * ey, true, k);
    } else if (disc > 0) {  // both ends outside: through the disk, or past it
      const double s1 = (-qb - sq) / qa, s2 = (-qb + sq) / qa;
      if (s1 > 0 && s2 < 1 && s1 < s2) {
        push(ax + s1 * ex, ay + s1 * ey, true, k);
        push(ax + s2 * ex, ay + s2 * ey, false, k);
      }
    }
  }
  if (m == 0) {
    if (!centre_inside) return false;
    o.area = kPi * r2;  // the disk lies inside the polygon
    o.cx = x0, o.cy = y0;
    return true;
  }
  // The ring's polygon, about its first point.
  double a2 = 0, sx = 0, sy = 0;
  for (std::size_t k = 1; k + 1 < m; ++k) {
    const double xa = ux[k] - ux[0], ya = uy[k] - uy[0];
    const double xb = ux[k + 1] - ux[0], yb = uy[k + 1] - uy[0];
    const double c = xa * yb - xb * ya;
    a2 += c;
    sx += c * (xa + xb);
    sy += c * (ya + yb);
  }
  double area = 0.5 * a2;
  double mx = 0.5 * a2 * ux[0] + sx / 6.0, my = 0.5 * a2 * uy[0] + sy / 6.0;  // first moment about the centre
  double qx[kRing], qy[kRing];
  int nc = 0;
  for (std::size_t k = 0; k < m; ++k) {
    if (!by_arc[k]) continue;
    // Arc from the exit Q (the ring point before) counter-clockwise to the entry P.
    const std::size_t kq = k == 0 ? m - 1 : k - 1;
    const double Qx = ux[kq], Qy = uy[kq], Px = ux[k], Py = uy[k];
    double phi = std::atan2(Qx * Py - Qy * Px, Qx * Px + Qy * Py);  // in (−π, π]
    if (edge_of[kq] == edge_of[k]) {
      // Exit and entry on one edge (the only edge that meets the disk): the arc
      // goes the long way round, φ ∈ [π, 2π], when the centre is inside the
      // polygon, else φ ∈ [0, π]; decided by the edges, not by the rounding of
      // a short chord. atan2 near ±π is the half turn either way.
      if (centre_inside) phi = phi < 0 ? phi + 2 * kPi : (phi > 0.5 * kPi ? phi : 2 * kPi);
      else if (phi < 0) phi = phi < -0.5 * kPi ? phi + 2 * kPi : 0.0;
    } else if (phi < 0) {
      // Exit and entry on different edges: a corner cut off the polygon. A
      // negative angle is the long way round, unless it is rounding of a
      // vanishing arc (a vertex on the circle).
      phi = phi > -1e-9 ? 0.0 : phi + 2 * kPi;
    }
    const double dx = Px - Qx, dy = Py - Qy, chord = std::hypot(dx, dy);
    area += 0.5 * r2 * x_minus_sin(phi);
    if (chord > 0) {
      const double h = 0.5 * chord, m3 = 2.0 / 3.0 * h * h * h / chord;  // along the chord's right normal
      mx += m3 * dy;
      my -= m3 * dx;
    }
  }
  // Crossings in ring order: each entry, and each point left along an arc (an exit).
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t k1 = k + 1 == m ? 0 : k + 1;
    if (by_arc[k] || by_arc[k1]) qx[nc] = x0 + ux[k], qy[nc] = y0 + uy[k], ++nc;
  }
  if (!(area > 0)) {
    o = ConvexOverlap{};
    return false;
  }
  o.area = area;
  o.cx = x0 + mx / area;
  o.cy = y0 + my / area;
  contact_line(qx, qy, nc, o);
  return true;
}

// Two disks: the lens. Fills area, centroid, crossings and the contact line (the
// common chord); the normal is left to fracdem::orient_contact_normal(). False when they do not overlap.
inline bool circle_circle(double x0, double y0, double r0, double x1, double y1, double r1, ConvexOverlap& o) {
  o = ConvexOverlap{};
  const double dx = x1 - x0, dy = y1 - y0, d = std::sqrt(dx * dx + dy * dy);
  const double delta = r0 + r1 - d;
  if (!(delta > 0)) return false;
  if (d <= std::fabs(r0 - r1)) {  // one inside the other: the smaller disk
    const bool first = r0 <= r1;
    const double rs = first ? r0 : r1;
    o.area = kPi * rs * rs;
    o.cx = first ? x0 : x1, o.cy = first ? y0 : y1;
    return true;
  }
  const double nx = dx / d, ny = dy / d;
  const double da = delta * (r1 + d - r0) / (2 * d);  // r0 − a
  const double db = delta * (r0 + d - r1) / (2 * d);  // r1 − (d − a)
  const double a = r0 - da, b = r1 - db;
  const double h = std::sqrt(std::max(da * (2 * r0 - da), 0.0));
  const double A0 = 0.5 * r0 * r0 * x_minus_sin(2 * std::atan2(h, a));
  const double A1 = 0.5 * r1 * r1 * x_minus_sin(2 * std::atan2(h, b));
  o.area = A0 + A1;
  if (!(o.area > 0)) {
    o = ConvexOverlap{};
    return false;
  }
  const double g = d * A1 / o.area;  // centroid, along n from x0
  o.cx = x0 + g * nx, o.cy = y0 + g * ny;
  const double qx[2] = {x0 + a * nx + h * ny, x0 + a * nx - h * ny};
  const double qy[2] = {y0 + a * ny - h * nx, y0 + a * ny + h * nx};
  contact_line(qx, qy, 2, o);
  return true;
}

// The lens area alone, for the energy integral.
inline double lens_area(double r0, double r1, double d) {
  ConvexOverlap o;
  return circle_circle(0, 0, r0, d, 0, r1, o) ? o.area : 0.0;
}

// ∫ A_lens dδ from first touch to the overlap δ = r0 + r1 − d: the elastic
// energy of F_n = E A / L_c between two disks is E/L_c times this. Gauss–Legendre
// with 16 points in t = √(r0 + r1 − s), where the integrand 2t A(r0 + r1 − t²) is
// smooth (A grows as δ^(3/2)); past containment (δ > 2 r_min) the area is
// constant and adds π r_min² per unit of δ.
inline double lens_depth_integral(double r0, double r1, double d) {
  const double R = r0 + r1, delta = R - d;
  if (!(delta > 0)) return 0.0;
  const double rs = std::min(r0, r1), full = 2 * rs;
  const double dl = std::min(delta, full);
  static constexpr double x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                  0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
  static constexpr double w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                  0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
  const double T = std::sqrt(dl), half = 0.5 * T;
  double sum = 0;
  for (int k = 0; k < 8; ++k)
    for (int s = -1; s <= 1; s += 2) {
      const double t = half * (1 + s * x[k]);
      sum += w[k] * 2 * t * lens_area(r0, r1, R - t * t);
    }
  return half * sum + (delta > full ? kPi * rs * rs * (delta - full) : 0.0);
}

}  // namespace fracdem::circle_overlap
