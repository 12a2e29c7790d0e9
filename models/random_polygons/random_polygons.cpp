// Voronoi-like random convex polygons filling a rectangle (granular packings of
// polygon particles for contact scenes, docs/physics.md "Overlapping polygons" and
// "Random lattice of Voronoi polygons"). No bonds.
//
// Sites: an nx × ny grid of square cells of side s (the spacing); the site
// rectangle is R = [0, nx s] × [0, ny s]. Polygon p = j nx + i (row-major) belongs
// to cell (i, j), whose site is the cell centre ((i + ½) s, (j + ½) s) moved by
// (2u − 1) · jitter · s/2 along x and along y, u from the counter-based generator:
// stream 0 of fracdem::uniform01(seed, p, ·) for x, stream 1 for y. u lies in the
// open interval (0, 1), so the site lies strictly inside its cell for any jitter
// ≤ 1; the sites are uniform in a square of side a = jitter · s centred on the
// cell (Wittel et al.'s a/L_c, 0.8 in its parameter table and here by default). The
// same seed gives the same polygons on any machine and thread count (the
// construction runs serially, polygon by polygon, in a fixed order).
//
// Cells: polygon p starts as R and is clipped (Sutherland–Hodgman, in coordinates
// relative to its site) by the perpendicular bisector of its site and the site of
// every other cell, taking the cells ring by ring: ring r holds the cells
// (i', j') with max(|i' − i|, |j' − j|) = r, each ring in row-major order. It
// stops after the first ring r ≥ 1 for which 2 max_v |v| ≤ (r + 1 − jitter) s over
// the vertices v of the clipped polygon (relative to the site), or once the
// rings cover the whole grid. The result is exactly the Voronoi cell of the
// site within R (up to rounding), by three facts:
//  (a) A site p' with |p' − p| ≥ 2 max_v |v| does not cut the convex polygon W:
//      every q of W has |q − p| ≤ max_v |v|, so |q − p'| ≥ |p' − p| − |q − p| ≥ |q − p|.
//  (b) The sites of cells outside ring r are at least (r + 1 − jitter) s from p:
//      along x (or y) the two sites lie in cells r + 1 or more apart, each within
//      jitter · s/2 of its cell centre. So by (a) the stop leaves out nothing.
//  (c) The stop comes at the latest after ring 3, and after ring 2 for jitter ≤
//      (3 − √2)/(1 + √2) ≈ 0.657. Covering: every point q of R lies in a closed
//      cell C whose site is within ρ = (1 + jitter) s/√2 of q (cell corner to
//      the far corner of the square the site is drawn from). Let W_k be p's
//      polygon clipped by the rings up to k ≥ 2. W_k lies inside the block of
//      cells of ring ≤ k: else the segment from p to a point of W_k outside the
//      block (inside W_k by convexity) would cross the block's boundary at a
//      point q' of a cell C' of ring k, and q' ∈ W_k gives |q' − p| ≤ |q' − p_C'| ≤ ρ,
//      while the block's boundary is at least (k + ½ − jitter/2) s ≥ 2 s > ρ from
//      p. So every q of W_k lies in a cell whose site was clipped against, and
//      |q − p| ≤ ρ. The stop test holds once 2ρ ≤ (k + 1 − jitter) s, that is
//      k ≥ √2 (1 + jitter) + jitter − 1: k = 3 for any jitter ≤ 1 (2√2 ≤ 3),
//      k = 2 up to jitter 0.657.
// Two rings are therefore NOT enough near jitter 1: with jitter 0.99 the sites
// (0.995, 0.5) s and (3.005, 0.5) s of cells (0, 0) and (3, 0) can share an empty
// circle (centre (2, 0.5) s, radius 1.005 s) when the six cells between them put
// their sites in the corners away from it, so cells three columns apart can be
// Voronoi neighbours; the adaptive stop handles such cases exactly. In practice
// most polygons stop after ring 2 (after ring 1 at jitter 0: the cell square).
// Cells at the border of R are clipped to R (the starting polygon), so the cells
// tile R exactly: no gaps, no overlaps.
//
// Vertex hygiene: while clipping, a new vertex closer than 1e-12 s to its
// predecessor (also the last to the first) is dropped, so a bisector through a
// vertex (four co-circular sites, or jitter 0, where the diagonal bisectors pass
// through the cell corners) leaves no zero-length edge. After the shrink and the
// move to world coordinates, a vertex whose two edges turn by less than 1e-12
// (|cross product| ≤ 1e-12 times the product of the edge lengths: collinear, or
// a zero-length edge) is dropped, repeatedly. Every cell keeps at least 3
// vertices (a Voronoi cell contains a disk around its site); fewer is an error.
//
// Shrink: each cell is scaled about its centroid by `shrink` (0 < shrink ≤ 1,
// default 0.9). A convex cell contains its centroid, so the scaled cell lies in
// the cell, strictly inside for shrink < 1: no two polygons overlap at the start
// (with shrink 1 neighbours share their edges).
//
// Storage: fracdem::set_polygon (fracdem/polygon.hpp): counter-clockwise
// vertices relative to the centroid, position = centroid, θ = 0, mass =
// density · area and moment of inertia = density · polar moment about the centroid
// (unit thickness), radius = circumradius about the centroid. The state has
// has_polygons and has_rotations set. Group flags are 0.
//
// Disks (disk_fraction f, optional): cell p becomes a disk when stream 2 of
// fracdem::uniform01(seed, p, ·) is below f, independently of the other cells
// and of the polygons' shapes (streams 0 and 1 are the sites), so f = 0 and an
// absent f give the same polygons. The disk is the largest one about the shrunk
// cell's centroid inside the shrunk cell: radius = the centroid's distance to
// the nearest edge line, so it lies inside its own cell and touches nobody at the
// start (for shrink 1 it may touch the neighbours' edges). Mass = density · π r²,
// moment of inertia = mass · r²/2, θ = 0, no vertices (a disk in the state).
// Mixed scenes need a contact law for disks among polygons: polygon_overlap.
//
// Sections: section_x = ny s and section_y = nx s (the site rectangle).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"
#include "fracdem/polygon.hpp"
#include "fracdem/random.hpp"

namespace {

using fracdem::Vec2;

// Keeps the part of the convex polygon `in` with d·q ≤ h (q relative to the
// site); `out` receives it. Returns false when nothing was cut (out untouched).
bool clip(const std::vector<Vec2>& in, double dx, double dy, double h, double eps2, std::vector<Vec2>& out) {
  const std::size_t n = in.size();
  double fmax = -std::numeric_limits<double>::infinity();
  for (const Vec2& v : in) fmax = std::max(fmax, dx * v.x + dy * v.y - h);
  if (fmax <= 0) return false;
  out.clear();
  auto push = [&](Vec2 v) {
    if (!out.empty()) {
      const double ex = v.x - out.back().x, ey = v.y - out.back().y;
      if (ex * ex + ey * ey < eps2) return;
    }
    out.push_back(v);
  };
  double fa = dx * in[0].x + dy * in[0].y - h;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = in[k], b = in[(k + 1) % n];
    const double fb = dx * b.x + dy * b.y - h;
    if (fa <= 0) push(a);
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      const double t = fa / (fa - fb);
      push(Vec2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
    fa = fb;
  }
  while (out.size() > 1) {
    const double ex = out.front().x - out.back().x, ey = out.front().y - out.back().y;
    if (ex * ex + ey * ey >= eps2) break;
    out.pop_back();
  }
  return true;
}

// Drops vertices whose edges turn by less than 1e-12 (collinear or zero-length
// edges), until none is left; the same cross product as set_polygon's convexity test.
void drop_straight(std::vector<Vec2>& v) {
  for (bool again = true; again && v.size() > 3;) {
    again = false;
    for (std::size_t k = 0; k < v.size() && v.size() > 3; ++k) {
      const std::size_t n = v.size();
      const Vec2 &a = v[(k + n - 1) % n], &b = v[k], &c = v[(k + 1) % n];
      const double e1x = b.x - a.x, e1y = b.y - a.y, e2x = c.x - b.x, e2y = c.y - b.y;
      const double cross = e1x * e2y - e1y * e2x;
      if (std::fabs(cross) <= 1e-12 * std::hypot(e1x, e1y) * std::hypot(e2x, e2y)) {
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(k));
        again = true;
        --k;
      }
    }
  }
}

class RandomPolygons final : public fracdem::Generator {
 public:
  explicit RandomPolygons(const fracdem::Params& p)
      : nx_(p.integer("nx")), ny_(p.integer("ny")), s_(p.number("spacing")), density_(p.number("density")),
        jitter_(p.number("jitter")), shrink_(p.number("shrink")),
        disk_fraction_(p.has("disk_fraction") ? p.number("disk_fraction") : 0.0), where_(p.where()) {}

  static void describe(fracdem::Schema& s) {
    s.integer("nx").min(1).max(1e8).required().doc("sites per row (one polygon per site)");
    s.integer("ny").min(1).max(1e8).required().doc("rows of sites");
    s.number("spacing").unit("m").positive().required().doc("site spacing s: cell side of the site grid");
    s.number("density").unit("kg/m^3").positive().required().doc(
        "mass density (unit thickness): mass = density · area, moment of inertia = density · polar moment");
    s.number("jitter").unit("1").min(0).max(1).fallback(0.8).doc(
        "sites uniform in a square of side jitter · spacing centred on each cell (0: square cells)");
    s.number("shrink").unit("1").min(0, true).max(1).fallback(0.9).doc(
        "each Voronoi cell is scaled by this factor about its centroid (< 1: no polygons touch at the start)");
    s.number("disk_fraction").unit("1").min(0).max(1).doc(
        "probability that a cell becomes a disk, the largest one about its centroid inside the shrunk cell "
        "(a mixed scene of disks and polygons, for polygon_overlap); absent: polygons only");
  }

  void generate(std::uint64_t seed, fracdem::GeneratedModel& m) override {
    const std::int64_t nx = nx_, ny = ny_;
    const std::size_t n = static_cast<std::size_t>(nx * ny);
    const double s = s_, W = nx * s, H = ny * s, half = 0.5 * jitter_ * s;
    const double eps2 = (1e-12 * s) * (1e-12 * s);

    // Sites, all first: every cell is clipped by its neighbours' sites.
    std::vector<double> sx(n), sy(n);
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const std::size_t p = static_cast<std::size_t>(j * nx + i);
        sx[p] = (i + 0.5) * s + half * (2 * fracdem::uniform01(seed, p, 0) - 1);
        sy[p] = (j + 0.5) * s + half * (2 * fracdem::uniform01(seed, p, 1) - 1);
      }

    auto& P = m.particles;
    P.has_rotations = true;
    P.has_polygons = true;
    P.resize(n);
    P.vertex_x.reserve(7 * n);
    P.vertex_y.reserve(7 * n);

    std::vector<Vec2> poly, tmp, world;
    const std::int64_t last_ring = std::max(nx, ny);
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const std::size_t p = static_cast<std::size_t>(j * nx + i);
        const double px = sx[p], py = sy[p];
        poly = {{-px, -py}, {W - px, -py}, {W - px, H - py}, {-px, H - py}};
        for (std::int64_t r = 1; r <= last_ring; ++r) {
          for (std::int64_t jj = std::max<std::int64_t>(j - r, 0); jj <= std::min(j + r, ny - 1); ++jj) {
            const bool edge_row = jj == j - r || jj == j + r;
            for (std::int64_t ii = std::max<std::int64_t>(i - r, 0); ii <= std::min(i + r, nx - 1); ++ii) {
              if (!edge_row && ii != i - r && ii != i + r) continue;  // inside the ring: done before
              const std::size_t q = static_cast<std::size_t>(jj * nx + ii);
              const double dx = sx[q] - px, dy = sy[q] - py;
              if (clip(poly, dx, dy, 0.5 * (dx * dx + dy * dy), eps2, tmp)) poly.swap(tmp);
            }
          }
          if (poly.size() < 3) break;
          double r2 = 0;
          for (const Vec2& v : poly) r2 = std::max(r2, v.x * v.x + v.y * v.y);
          const double gap = (static_cast<double>(r) + 1 - jitter_) * s;
          if (4 * r2 <= gap * gap) break;
        }
        if (poly.size() < 3) fail(p, i, j, "its Voronoi cell degenerated to " + std::to_string(poly.size()) + " vertices");
        const fracdem::PolygonGeometry g = fracdem::polygon_geometry(poly.data(), poly.size());
        world.clear();
        for (const Vec2& v : poly)
          world.push_back(Vec2{px + (g.cx + shrink_ * (v.x - g.cx)), py + (g.cy + shrink_ * (v.y - g.cy))});
        drop_straight(world);
        if (world.size() < 3) fail(p, i, j, "fewer than 3 vertices are left after removing collinear ones");
        if (disk_fraction_ > 0 && fracdem::uniform01(seed, p, 2) < disk_fraction_) {
          set_disk(P, p, world);
          continue;
        }
        if (P.vertex_x.size() + world.size() > std::numeric_limits<std::uint32_t>::max())
          throw std::runtime_error(where_ + ".nx: " + std::to_string(nx) + " × " + std::to_string(ny) +
                                   " polygons have more vertices than the state's 32-bit offsets hold");
        fracdem::set_polygon(P, p, world, density_);
      }
    m.families.clear();
    m.bonds.clear();
    m.section_x = H;
    m.section_y = W;
  }

 private:
  // Particle p as the largest disk about the centroid of the convex polygon v.
  void set_disk(fracdem::ParticleState& P, std::size_t p, const std::vector<Vec2>& v) const {
    const fracdem::PolygonGeometry g = fracdem::polygon_geometry(v.data(), v.size());
    double r = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 a = v[k], b = v[(k + 1) % v.size()];
      const double ex = b.x - a.x, ey = b.y - a.y;
      r = std::min(r, std::fabs(ex * (g.cy - a.y) - ey * (g.cx - a.x)) / std::hypot(ex, ey));
    }
    if (!(r > 0)) throw std::runtime_error(where_ + ": the disk of cell " + std::to_string(p) + " has no radius");
    P.x[p] = g.cx, P.y[p] = g.cy;
    P.theta[p] = 0;
    P.radius[p] = r;
    P.mass[p] = density_ * kPi * r * r;
    P.inertia[p] = 0.5 * P.mass[p] * r * r;
    P.vertex_offset[p + 1] = P.vertex_offset[p];  // no vertices; set here, since a run of disks
  }                                              // is more than set_polygon's carry-forward mends

  [[noreturn]] void fail(std::size_t p, std::int64_t i, std::int64_t j, const std::string& why) const {
    throw std::runtime_error(where_ + ": polygon " + std::to_string(p) + " (cell " + std::to_string(i) + ", " +
                             std::to_string(j) + "): " + why);
  }

 public:
  Size estimate() const override {
    const double n = double(nx_) * double(ny_);
    return {n, 0, 8.0 * n};  // Voronoi-like cells: six vertices on average
  }

 private:
  std::int64_t nx_, ny_;
  static constexpr double kPi = 3.14159265358979323846;
  double s_, density_, jitter_, shrink_, disk_fraction_;
  std::string where_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "random_polygons", "1.0.0", RandomPolygons,
               "Voronoi-like random convex polygons (jittered square grid of sites, cells shrunk about their "
               "centroids) in a rectangle; no bonds")
