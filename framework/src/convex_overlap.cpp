// Sutherland–Hodgman clipping with owner tags on the edges; see
// fracdem/convex_overlap.hpp for the contract and the degenerate cases.

#include "fracdem/convex_overlap.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace fracdem {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;

// Owner of a ring edge: on A's boundary, on B's, or on both (collinear edges).
constexpr unsigned char kOnA = 0, kOnB = 1, kShared = 2;

// A ring vertex and the owner of the edge that leaves it.
struct Vertex {
  Point p;
  unsigned char owner;
};

// Clipping a convex k-gon by one line adds at most one vertex.
constexpr std::size_t kRing = 2 * kMaxPolygonVertices + 2;

class Ring {
 public:
  std::size_t size() const { return n_; }
  const Vertex& operator[](std::size_t k) const { return v_[k]; }
  void clear() { n_ = 0; }
  // Appends p; a point equal to the last one merges with it and keeps the
  // later owner, since the zero-length edge between them carries nothing.
  void push(const Point& p, unsigned char owner) {
    if (n_ > 0 && v_[n_ - 1].p == p) {
      v_[n_ - 1].owner = owner;
      return;
    }
    v_[n_++] = Vertex{p, owner};
  }
  // Closes the ring: a last vertex equal to the first merges into the first
  // (whose owner is the later one in ring order).
  void close() {
    if (n_ > 1 && v_[n_ - 1].p == v_[0].p) --n_;
  }
  Vertex& back() { return v_[n_ - 1]; }

 private:
  Vertex v_[kRing];
  std::size_t n_ = 0;
};

// Point where the segment c → d crosses the line a → b; c and d are strictly on
// opposite sides (decided exactly), so the parameter is clamped into [0, 1]
// against rounding of this inexact construction.
Point cut(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double sc = ex * (c.y() - a.y()) - ey * (c.x() - a.x());
  const double sd = ex * (d.y() - a.y()) - ey * (d.x() - a.x());
  const double den = sc - sd;
  const double t = den != 0 ? std::clamp(sc / den, 0.0, 1.0) : 0.5;
  return Point(c.x() + t * (d.x() - c.x()), c.y() + t * (d.y() - c.y()));
}

// Keeps the part of `in` on the left of a → b (or on the line); edges along the
// line get `owner`, subject edges lying on the line become shared.
void clip(const Ring& in, const Point& a, const Point& b, unsigned char owner, Ring& out) {
  out.clear();
  const std::size_t m = in.size();
  if (m == 0) return;
  CGAL::Orientation side[kRing];
  for (std::size_t k = 0; k < m; ++k) side[k] = CGAL::orientation(a, b, in[k].p);
  bool first_edge_shared = false;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t k1 = (k + 1) % m;
    const bool cin = side[k] != CGAL::RIGHT_TURN, nin = side[k1] != CGAL::RIGHT_TURN;
    if (cin && nin) {
      // An edge with both ends on the line lies on both boundaries. Its owner
      // sits on the vertex it leaves: the last one emitted (for k = 0, the one
      // emitted last of all).
      if (side[k] == CGAL::COLLINEAR && side[k1] == CGAL::COLLINEAR && owner != in[k].owner) {
        if (k == 0) first_edge_shared = true;
        else if (out.size() > 0) out.back().owner = kShared;
      }
      out.push(in[k1].p, in[k1].owner);
    } else if (cin) {  // leaving: the boundary goes on along the clip line
      out.push(side[k] == CGAL::COLLINEAR ? in[k].p : cut(a, b, in[k].p, in[k1].p), owner);
    } else if (nin) {  // entering: along the subject edge to its end
      out.push(side[k1] == CGAL::COLLINEAR ? in[k1].p : cut(a, b, in[k].p, in[k1].p), in[k].owner);
      out.push(in[k1].p, in[k1].owner);
    }
  }
  if (first_edge_shared && out.size() > 0 && out.back().p == in[0].p) out.back().owner = kShared;
  out.close();
}

// Area, centroid and contact line of the clipped ring; false if it has no area.
bool finish(const Ring& r, double xa, double ya, double xb, double yb, bool fixed_normal, ConvexOverlap& o) {
  const std::size_t m = r.size();
  if (m < 3) return false;
  // Shoelace sums about the first vertex, so nothing cancels for a small region far from the origin.
  const double ox = r[0].p.x(), oy = r[0].p.y();
  double a2 = 0, sx = 0, sy = 0;
  for (std::size_t k = 1; k + 1 < m; ++k) {
    const double x0 = r[k].p.x() - ox, y0 = r[k].p.y() - oy;
    const double x1 = r[k + 1].p.x() - ox, y1 = r[k + 1].p.y() - oy;
    const double c = x0 * y1 - x1 * y0;
    a2 += c;
    sx += c * (x0 + x1);
    sy += c * (y0 + y1);
  }
  if (!(a2 > 0)) return false;  // touching only (collinear ring), or rounding noise of zero area
  o.area = 0.5 * a2;
  o.cx = ox + sx / (3.0 * a2);
  o.cy = oy + sy / (3.0 * a2);

  // Crossing points: where the boundary passes from A's to B's. A run of shared
  // edges (collinear boundaries) counts as one crossing at its midpoint, so two
  // aligned squares get a contact line parallel to their faces.
  // The walk starts at a vertex whose incoming edge is not shared, so no run
  // wraps past the start; with every edge shared (identical polygons) there is none.
  Point cross[kRing];
  int nc = 0;
  std::size_t k0 = 0;
  while (k0 < m && r[(k0 + m - 1) % m].owner == kShared) ++k0;
  std::size_t run_start = 0;
  for (std::size_t u = 0; k0 < m && u < m; ++u) {
    const std::size_t k = (k0 + u) % m;
    const unsigned char before = r[(k + m - 1) % m].owner, after = r[k].owner;
    if (before == after) continue;
    if (after == kShared) run_start = k;
    else if (before == kShared) cross[nc++] = CGAL::midpoint(r[run_start].p, r[k].p);
    else cross[nc++] = r[k].p;
  }
  o.crossings = nc;
  o.line_length = 0;
  if (nc >= 2) {
    int best_a = 0, best_b = 1;
    double best = -1;
    for (int u = 0; u < nc; ++u)
      for (int w = u + 1; w < nc; ++w) {
        const double dx = cross[w].x() - cross[u].x(), dy = cross[w].y() - cross[u].y();
        const double d2 = dx * dx + dy * dy;
        if (d2 > best) best = d2, best_a = u, best_b = w;
      }
    o.p1x = cross[best_a].x(), o.p1y = cross[best_a].y();
    o.p2x = cross[best_b].x(), o.p2y = cross[best_b].y();
    o.line_length = std::sqrt(best);
  }
  if (!fixed_normal) orient_contact_normal(o, xa, ya, xb, yb);
  return true;
}

void load(Ring& r, const double* x, const double* y, std::size_t n, unsigned char owner) {
  r.clear();
  for (std::size_t k = 0; k < n; ++k) r.push(Point(x[k], y[k]), owner);
  r.close();
}

void reset(ConvexOverlap& o) { o = ConvexOverlap{}; }

}  // namespace

bool convex_overlap(const double* ax, const double* ay, std::size_t na, const double* bx, const double* by,
                    std::size_t nb, double xa, double ya, double xb, double yb, ConvexOverlap& out) {
  reset(out);
  if (na < 3 || nb < 3 || na > kMaxPolygonVertices || nb > kMaxPolygonVertices) return false;
  Ring r0, r1;
  load(r0, ax, ay, na, 0);
  Ring* in = &r0;
  Ring* res = &r1;
  // An edge line of B with A's circumcircle (about xa, ya) strictly inside would
  // leave the ring (a part of A) unchanged: skip it. About half of B's edges face
  // away from A, so this halves the predicate calls of a typical contact.
  double ra2 = 0;
  for (std::size_t k = 0; k < na; ++k)
    ra2 = std::max(ra2, (ax[k] - xa) * (ax[k] - xa) + (ay[k] - ya) * (ay[k] - ya));
  ra2 *= 1 + 1e-9;  // margin for the rounding of this double-precision test
  for (std::size_t e = 0; e < nb && in->size() > 0; ++e) {
    const std::size_t e1 = (e + 1) % nb;
    const double ex = bx[e1] - bx[e], ey = by[e1] - by[e];
    const double d = ex * (ya - by[e]) - ey * (xa - bx[e]);  // |e| × distance of (xa, ya), > 0 inside
    if (d > 0 && d * d > ra2 * (ex * ex + ey * ey)) continue;
    clip(*in, Point(bx[e], by[e]), Point(bx[e1], by[e1]), 1, *res);
    std::swap(in, res);
  }
  if (!finish(*in, xa, ya, xb, yb, false, out)) {
    reset(out);
    return false;
  }
  return true;
}

bool halfplane_overlap(const double* bx, const double* by, std::size_t nb, double qx, double qy, double mx,
                       double my, ConvexOverlap& out) {
  reset(out);
  if (nb < 3 || nb > kMaxPolygonVertices) return false;
  Ring r0, r1;
  load(r0, bx, by, nb, 1);
  // The kept side {(p − q)·m < 0} is the left of q → q + e with e = (−m_y, m_x),
  // whose left normal (−e_y, e_x) is −m.
  clip(r0, Point(qx, qy), Point(qx - my, qy + mx), 0, r1);
  if (!finish(r1, 0, 0, 0, 0, true, out)) {
    reset(out);
    return false;
  }
  out.nx = mx, out.ny = my;
  return true;
}

}  // namespace fracdem
