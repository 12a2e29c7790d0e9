// The vectorizable random lattice of Moukarzel & Herrmann (docs/physics.md "Random
// lattice of Voronoi polygons", the HPFRCC model of the seed chapter): polygonal
// particles from the Voronoi cells of one random point per lattice site, joined by
// beams along the lattice.
//
// Points. Site (i, j) has index j nx + i (row-major).
//  - Square lattice: the site sits at ((i + ½) L_c, (j + ½) L_c); its point is
//    uniform in the square of side a L_c centred on it: x += (2u − 1) a L_c/2 with u
//    = fracdem::uniform01(seed, site, 0), y likewise with stream 1 (the draws of
//    random_polygons, so the two generators give the same points for the same
//    seed). Outline [0, nx L_c] × [0, ny L_c]: each site's square cell of the
//    regular lattice.
//  - Hexagonal cells (triangular arrangement of sites): rows j at y = (j + ½) h, h =
//    L_c √3/2, x = (i + ½ + ½ [j odd]) L_c. The point is uniform in the regular
//    hexagon of inradius a L_c/2 centred on the site, oriented like the regular
//    Voronoi cell (vertical sides, corners up and down), so a = 1 throws the point
//    anywhere in its regular cell, as the square of side L_c does on the square
//    lattice. Drawn by rejection from the bounding box: attempt k uses streams 2k
//    and 2k + 1 of uniform01(seed, site, ·); 3/4 of the box is hexagon, so 64
//    attempts fail with probability 4^−64, and then the site itself is taken:
//    deterministic either way. Outline [0, (nx + ½) L_c] × [0, ny h]: it holds the
//    regular cells of both the even rows (x from 0 to nx L_c) and the odd rows
//    (½ L_c to (nx + ½) L_c); [0, nx L_c] would put the last site of the odd rows on
//    the outline. Along x the hexagon keeps every point inside the outline; along
//    y its corners reach a L_c/√3 from the site, past the outline h/2 away once
//    a > 3/4, so draws outside the open outline are rejected too: in the bottom
//    and top rows the point is uniform in the hexagon's part inside the specimen.
//    At a = 0 the cells are regular hexagons of side L_c/√3 except at the border:
//    the end cells of each row take the half-cells that no site owns (the first
//    cell of an even row and the last of an odd row reach the outline with a
//    vertical side, the others reach it at a corner), and the bottom and top
//    rows reach the outline with vertical sides (pentagons of the regular area).
//
// Notches (docs/models/hpfrcc.md, the notched beam in three-point bending): a slot
// [at − w/2, at + w/2] along one outline edge, `depth` deep from it. Points in the
// closed slot are removed before the triangulation, so the cells of the remaining
// points still tile the outline, and the slot is then cut out of the cells (below).
//
// Cells. A CGAL Delaunay_triangulation_2 (exact predicates, inexact constructions,
// the site index in the vertex info) of the kept points gives each point its
// Delaunay neighbours; its Voronoi cell within the outline is the outline rectangle
// clipped (Sutherland–Hodgman, in coordinates relative to the point) by the
// perpendicular bisector of the point and each Delaunay neighbour, taken in
// increasing site index, so the result depends on the set of neighbours only and
// not on the triangulation's internal order (the cocircular points of a = 0 give
// several valid triangulations; they differ only by zero-length Voronoi edges).
// Every edge of a clipped polygon carries a label: the site whose bisector made it,
// kLeft/kRight/kBottom/kTop for the outline, notch_label(k, t) for the lines of
// notch k. The label of an edge survives later clips; the edge that leaves a kept
// vertex towards a cut-away one is the new cut, also when that vertex lies exactly
// on the cut line (at a = 0 the diagonal bisectors pass through the cell corners);
// a new vertex closer than 1e-10 L_c to the previous one is merged into it and
// hands it the new edge's label (the zero-length edge between them vanishes, the
// edge after it is the new one).
// The common side of the cells of A and B is A's edge labelled B; mathematically it
// is also B's edge labelled A (the two cells compute it from different bisector
// intersections, so they agree to rounding; the tests check 1e-12 L_c).
//
// Notch cuts. For each notch, a cell (or piece) P that overlaps the open slot by
// more than 1e-12 L_c² is cut. If P minus the slot is convex it is P clipped by one
// of the slot's three side half-planes (beyond the tip, beside it at either side);
// that is recognised by the area: area(P ∩ H) = area(P) − area(P ∩ slot) to
// 1e-12 L_c². P stays one particle then. Otherwise (P holds a corner of the slot's
// tip, so P minus the slot is L-shaped or worse, or P spans the slot below its tip
// and falls in two) P is split into the convex pieces P ∩ beyond-tip, P ∩ beside-low
// ∩ below-tip, P ∩ beside-high ∩ below-tip, in this order, dropping pieces of area
// ≤ 1e-12 L_c²; the three regions partition the outline minus the slot, so the
// pieces tile P minus the slot exactly. The pieces of one cell that share a side
// (along the tip line) are bonded to each other, width that side. Notches may not
// meet each other (spec_from), so the areas add up to outline minus slots.
//
// Bonds. The lattice gives the connectivity (Moukarzel & Herrmann's "vectorizable"
// point: every site has the same, fixed neighbours, whatever the disorder): square
// lattice right and up (4 neighbours), triangular arrangement the 6 nearest sites.
// A lattice pair gets a bond for every pair of their pieces whose edges labelled
// with each other overlap by more than 1e-9 L_c (one bond when neither is cut);
// width = that overlap, the common side h_ij = e_ij of docs/physics.md "Random
// lattice of Voronoi polygons". Delaunay neighbours that are not lattice neighbours
// are never bonded; lattice neighbours whose cells share no side (at large a a
// third cell cuts between them) are not bonded and are counted
// (Stats::pairs_without_common_side), as are pairs whose common side
// lies wholly in a slot (Stats::cut_by_notches). Measured over 10 seeds of 100 ×
// 100 sites (tests/framework_units/test_random_lattice.cpp): on the square lattice
// no pair loses its side up to a = 0.55, 0.005 % at 0.6, 1.2 % at Wittel et al.'s a =
// 0.8, 6.3 % at 1; the triangular arrangement loses more (its Delaunay edges flip
// sooner: 0.14 % at 0.5, 5.2 % at 0.8, 11.8 % at 1).
//
// Vertex hygiene, as in random_polygons: after the move to world coordinates a
// vertex whose edges turn by less than 1e-12 (cross product ≤ 1e-12 times the
// product of the edge lengths; this also drops a turn the wrong way that rounding
// can make of an almost straight corner) is dropped, repeatedly, the merged edge
// keeping the label of the longer one. Every particle keeps at least 3 vertices.
//
// Particles: fracdem::set_polygon (mass = density · area, inertia about the
// centroid, position = centroid), in site order, the pieces of a cell in the order
// above. Groups: bit 0 left, 1 right, 2 bottom, 3 top: particles with an edge
// labelled with that outline side (a slot's faces are not outline). The same scene
// seed gives the same lattice whatever the thread count: the points come from
// counter-based draws and everything after them runs serially in a fixed order.

#include "random_lattice.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "fracdem/polygon.hpp"
#include "fracdem/random.hpp"

namespace fracdem::random_lattice {

namespace {

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

struct Poly {
  std::vector<Vec2> v;
  std::vector<std::int64_t> l;  // l[k]: edge v[k] → v[k + 1]
  void swap(Poly& o) { v.swap(o.v), l.swap(o.l); }
};

// A half-plane d · q ≤ h in world coordinates; `label` names its boundary line.
struct Half {
  double dx, dy, h;
  std::int64_t label;
  Half flip() const { return Half{-dx, -dy, -h, label}; }
};

double area(const Poly& p) {
  if (p.v.size() < 3) return 0;
  return polygon_geometry(p.v.data(), p.v.size()).area;
}

// Keeps the part of `in` (relative to origin o) with d · (q + o) ≤ h; the cut edge
// gets the half-plane's label. Returns false when nothing was cut (out untouched);
// out is empty when nothing is left. A bisector is given relative to o already
// (relative = true, h = |d|²/2): no digits lost to d · o far from the origin.
bool clip(const Poly& in, const Half& H, Vec2 o, double eps2, Poly& out, bool relative = false) {
  const double h = relative ? H.h : H.h - (H.dx * o.x + H.dy * o.y);
  const std::size_t n = in.v.size();
  double fmax = -std::numeric_limits<double>::infinity();
  for (const Vec2& v : in.v) fmax = std::max(fmax, H.dx * v.x + H.dy * v.y - h);
  if (fmax <= 0) return false;
  out.v.clear();
  out.l.clear();
  auto push = [&](Vec2 v, std::int64_t label) {
    if (!out.v.empty()) {
      const double ex = v.x - out.v.back().x, ey = v.y - out.v.back().y;
      if (ex * ex + ey * ey < eps2) {
        out.l.back() = label;  // the edge between them has no length: the new one follows
        return;
      }
    }
    out.v.push_back(v);
    out.l.push_back(label);
  };
  double fa = H.dx * in.v[0].x + H.dy * in.v[0].y - h;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = in.v[k], b = in.v[(k + 1) % n];
    const double fb = H.dx * b.x + H.dy * b.y - h;
    // a on the line with b outside: the edge leaving a now runs along the cut.
    if (fa <= 0) push(a, fa == 0 && fb > 0 ? H.label : in.l[k]);
    if (fa < 0 && fb > 0) {
      const double t = fa / (fa - fb);
      push(Vec2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, H.label);  // leaves: along the cut
    } else if (fa > 0 && fb < 0) {
      const double t = fa / (fa - fb);
      push(Vec2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, in.l[k]);  // enters: the rest of this edge
    }
    fa = fb;
  }
  while (out.v.size() > 1) {
    const double ex = out.v.front().x - out.v.back().x, ey = out.v.front().y - out.v.back().y;
    if (ex * ex + ey * ey >= eps2) break;
    out.v.pop_back();
    out.l.pop_back();
  }
  if (out.v.size() < 3) out.v.clear(), out.l.clear();
  return true;
}

// clip() that always writes out (a copy when nothing was cut).
void clip_to(const Poly& in, const Half& H, Vec2 o, double eps2, Poly& out) {
  if (!clip(in, H, o, eps2, out)) out = in;
}

// Drops vertices that turn by less than 1e-12 (or the wrong way); the merged edge
// keeps the label of the longer of its two parts.
void drop_straight(Poly& p) {
  auto& v = p.v;
  for (bool again = true; again && v.size() > 3;) {
    again = false;
    for (std::size_t k = 0; k < v.size() && v.size() > 3; ++k) {
      const std::size_t n = v.size(), km = (k + n - 1) % n;
      const Vec2 &a = v[km], &b = v[k], &c = v[(k + 1) % n];
      const double e1x = b.x - a.x, e1y = b.y - a.y, e2x = c.x - b.x, e2y = c.y - b.y;
      const double l1 = std::hypot(e1x, e1y), l2 = std::hypot(e2x, e2y);
      if (e1x * e2y - e1y * e2x <= 1e-12 * l1 * l2) {
        if (l2 > l1) p.l[km] = p.l[k];
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(k));
        p.l.erase(p.l.begin() + static_cast<std::ptrdiff_t>(k));
        again = true;
        if (k > 0) --k;
      }
    }
  }
}

// Length along which edge a0→a1 and edge b0→b1, on one line, overlap.
double overlap(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const double ux = a1.x - a0.x, uy = a1.y - a0.y, len = std::hypot(ux, uy);
  if (len == 0) return 0;
  const double t0 = ((b0.x - a0.x) * ux + (b0.y - a0.y) * uy) / len;
  const double t1 = ((b1.x - a0.x) * ux + (b1.y - a0.y) * uy) / len;
  return std::max(0.0, std::min(len, std::max(t0, t1)) - std::max(0.0, std::min(t0, t1)));
}

// Total overlap of a's edges labelled la with b's edges labelled lb.
double shared(const Piece& a, std::int64_t la, const Piece& b, std::int64_t lb) {
  double s = 0;
  const std::size_t na = a.v.size(), nb = b.v.size();
  for (std::size_t k = 0; k < na; ++k) {
    if (a.label[k] != la) continue;
    for (std::size_t q = 0; q < nb; ++q)
      if (b.label[q] == lb) s += overlap(a.v[k], a.v[(k + 1) % na], b.v[q], b.v[(q + 1) % nb]);
  }
  return s;
}

// The half-planes of notch k: beyond its tip, beside it below / above `at`, below the tip.
struct NotchPlanes {
  Half beyond, low, high, below;
};

NotchPlanes planes(const Spec& s, std::size_t k) {
  const Notch& n = s.notches[k];
  const double s0 = n.at - 0.5 * n.width, s1 = n.at + 0.5 * n.width, D = n.depth;
  const double W = s.width(), H = s.height();
  const std::int64_t tip = notch_label(k, 0), lo = notch_label(k, 1), hi = notch_label(k, 2);
  NotchPlanes p{};
  switch (n.edge) {
    case 0:  // bottom: depth along +y
      p.beyond = {0, -1, -D, tip}, p.below = {0, 1, D, tip};
      p.low = {1, 0, s0, lo}, p.high = {-1, 0, -s1, hi};
      break;
    case 1:  // top: depth along −y
      p.beyond = {0, 1, H - D, tip}, p.below = {0, -1, -(H - D), tip};
      p.low = {1, 0, s0, lo}, p.high = {-1, 0, -s1, hi};
      break;
    case 2:  // left: depth along +x
      p.beyond = {-1, 0, -D, tip}, p.below = {1, 0, D, tip};
      p.low = {0, 1, s0, lo}, p.high = {0, -1, -s1, hi};
      break;
    default:  // right: depth along −x
      p.beyond = {1, 0, W - D, tip}, p.below = {-1, 0, -(W - D), tip};
      p.low = {0, 1, s0, lo}, p.high = {0, -1, -s1, hi};
      break;
  }
  return p;
}

// Inside the closed slot of notch n.
bool in_slot(const Spec& s, const Notch& n, double x, double y, bool closed) {
  double along, depth;
  switch (n.edge) {
    case 0: along = x, depth = y; break;
    case 1: along = x, depth = s.height() - y; break;
    case 2: along = y, depth = x; break;
    default: along = y, depth = s.width() - x; break;
  }
  const double s0 = n.at - 0.5 * n.width, s1 = n.at + 0.5 * n.width;
  if (closed) return along >= s0 && along <= s1 && depth <= n.depth;
  return along > s0 && along < s1 && depth < n.depth;
}

Vec2 point(const Spec& s, std::uint64_t seed, std::int64_t i, std::int64_t j) {
  const std::uint64_t site = static_cast<std::uint64_t>(j * s.nx + i);
  const double L = s.spacing, a = s.disorder;
  if (!s.hexagonal)
    return Vec2{(i + 0.5) * L + 0.5 * a * L * (2 * uniform01(seed, site, 0) - 1),
                (j + 0.5) * L + 0.5 * a * L * (2 * uniform01(seed, site, 1) - 1)};
  const double h = L * std::sqrt(3.0) / 2, r = 0.5 * a * L, R = 2 * r / std::sqrt(3.0);
  Vec2 c{(i + 0.5 + ((j & 1) ? 0.5 : 0.0)) * L, (j + 0.5) * h};
  const double top = s.height();
  for (std::uint64_t k = 0; k < 64; ++k) {
    const double dx = r * (2 * uniform01(seed, site, 2 * k) - 1), dy = R * (2 * uniform01(seed, site, 2 * k + 1) - 1);
    if (0.5 * std::fabs(dx) + 0.5 * std::sqrt(3.0) * std::fabs(dy) <= r && c.y + dy > 0 && c.y + dy < top)
      return Vec2{c.x + dx, c.y + dy};
  }
  return c;
}

// Lattice neighbours of site (i, j) with a higher index, in a fixed order: square
// right, up; triangular arrangement right, upper left, upper right. -1: none.
int upper_neighbours(const Spec& s, std::int64_t i, std::int64_t j, std::int64_t out[3]) {
  const std::int64_t nx = s.nx, ny = s.ny;
  int n = 0;
  auto add = [&](std::int64_t ii, std::int64_t jj) {
    out[n++] = (ii >= 0 && ii < nx && jj < ny) ? jj * nx + ii : -1;
  };
  add(i + 1, j);
  if (!s.hexagonal) {
    add(i, j + 1);
  } else if ((j & 1) == 0) {
    add(i - 1, j + 1), add(i, j + 1);
  } else {
    add(i, j + 1), add(i + 1, j + 1);
  }
  return n;
}

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;

}  // namespace

double Spec::width() const { return hexagonal ? (static_cast<double>(nx) + 0.5) * spacing : nx * spacing; }
double Spec::height() const {
  return hexagonal ? static_cast<double>(ny) * spacing * std::sqrt(3.0) / 2 : ny * spacing;
}

bool Spec::in_material(double x, double y) const {
  if (!(x >= 0 && x <= width() && y >= 0 && y <= height())) return false;
  for (const Notch& n : notches)
    if (in_slot(*this, n, x, y, false)) return false;
  return true;
}

void describe(Schema& s) {
  s.string("lattice").choices({"square", "hexagonal"}).fallback(std::string("square")).doc(
      "square: sites on a square grid, 4 neighbours; hexagonal: triangular arrangement of sites (hexagonal "
      "cells), 6 neighbours");
  s.integer("nx").min(1).max(1e8).required().doc("sites per row (one Voronoi cell per site)");
  s.integer("ny").min(1).max(1e8).required().doc("rows of sites");
  s.number("spacing").unit("m").positive().required().doc(
      "lattice spacing L_c: the square cell side, or the distance of neighbouring sites in the hexagonal "
      "arrangement (rows L_c √3/2 apart)");
  s.number("disorder").unit("1").min(0).max(1).fallback(0.8).doc(
      "a/L_c: each point is uniform in a square of side a (hexagonal: a regular hexagon of inradius a/2) "
      "centred on its site; 0 gives the regular lattice");
  s.number("density").unit("kg/m^3").positive().required().doc(
      "mass density (unit thickness): mass = density · area, moment of inertia = density · polar moment");
  s.number("min_piece_area").unit("L_c^2").min(0).max(0.5).fallback(0.1).doc(
      "pieces a notch cuts to less than this area are left out (slivers beside a slot would set the time "
      "step); 0 keeps every piece");
  s.list("notches", [](Schema& e) {
     e.string("edge").choices({"bottom", "top", "left", "right"}).required().doc(
         "outline edge the slot is cut into");
     e.number("at").unit("m").required().doc(
         "centre of the slot along its edge (x for bottom and top, y for left and right)");
     e.number("depth").unit("m").positive().required().doc("depth of the slot from its edge");
     e.number("width").unit("m").positive().required().doc("width of the slot along its edge");
   }).fallback(ParamList{}).doc(
      "rectangular slots cut into the outline; cells they cut are clipped, or split into convex pieces");
}

Spec spec_from(const Params& p) {
  Spec s;
  s.hexagonal = p.string("lattice") == "hexagonal";
  s.nx = p.integer("nx");
  s.ny = p.integer("ny");
  s.spacing = p.number("spacing");
  s.disorder = p.number("disorder");
  s.min_piece_area = p.number("min_piece_area");
  s.density = p.number("density");
  // Particle indices are 32-bit; a notch adds at most two pieces per cell it splits.
  if (static_cast<double>(s.nx) * static_cast<double>(s.ny) > 1.0e9)
    throw std::runtime_error(p.where() + ".nx: " + std::to_string(s.nx) + " × " + std::to_string(s.ny) +
                             " sites; expected at most 1e9 (32-bit particle indices)");
  const auto& items = p.list("notches");
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Params& e = items[k];
    Notch n;
    const std::string& edge = e.string("edge");
    n.edge = edge == "bottom" ? 0 : edge == "top" ? 1 : edge == "left" ? 2 : 3;
    n.at = e.number("at");
    n.depth = e.number("depth");
    n.width = e.number("width");
    const bool horizontal = n.edge <= 1;
    const double along = horizontal ? s.width() : s.height(), across = horizontal ? s.height() : s.width();
    const std::string along_name = horizontal ? "width" : "height", across_name = horizontal ? "height" : "width";
    if (!(n.depth < across))
      throw std::runtime_error(e.where() + ".depth: " + fmt(n.depth) + " m reaches through the specimen from its " +
                               edge + " edge; expected less than the specimen " + across_name + " " + fmt(across) +
                               " m");
    if (!(n.width < along))
      throw std::runtime_error(e.where() + ".width: " + fmt(n.width) + " m is not narrower than the " + edge +
                               " edge; expected less than the specimen " + along_name + " " + fmt(along) + " m");
    const double s0 = n.at - 0.5 * n.width, s1 = n.at + 0.5 * n.width;
    if (!(s0 > 0 && s1 < along))
      throw std::runtime_error(e.where() + ".at: the slot [" + fmt(s0) + ", " + fmt(s1) + "] m runs off the " + edge +
                               " edge [0, " + fmt(along) + "] m; expected " + fmt(0.5 * n.width) + " < at < " +
                               fmt(along - 0.5 * n.width) + " m, found " + fmt(n.at) + " m");
    s.notches.push_back(n);
  }
  // Slots must keep apart: a cell cut by two slots stays exact, but slots that meet
  // would make the material area ambiguous (and may cut the specimen in two).
  auto box = [&](const Notch& n, double b[4]) {
    const double s0 = n.at - 0.5 * n.width, s1 = n.at + 0.5 * n.width, W = s.width(), H = s.height();
    switch (n.edge) {
      case 0: b[0] = s0, b[1] = s1, b[2] = 0, b[3] = n.depth; break;
      case 1: b[0] = s0, b[1] = s1, b[2] = H - n.depth, b[3] = H; break;
      case 2: b[0] = 0, b[1] = n.depth, b[2] = s0, b[3] = s1; break;
      default: b[0] = W - n.depth, b[1] = W, b[2] = s0, b[3] = s1; break;
    }
  };
  for (std::size_t k = 0; k < s.notches.size(); ++k)
    for (std::size_t q = 0; q < k; ++q) {
      double a[4], b[4];
      box(s.notches[k], a);
      box(s.notches[q], b);
      if (a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3])
        throw std::runtime_error(items[k].where() + ": the slot [" + fmt(a[0]) + ", " + fmt(a[1]) + "] × [" +
                                 fmt(a[2]) + ", " + fmt(a[3]) + "] m meets the slot of notches[" + std::to_string(q) +
                                 "] ([" + fmt(b[0]) + ", " + fmt(b[1]) + "] × [" + fmt(b[2]) + ", " + fmt(b[3]) +
                                 "] m); expected slots that keep apart");
    }
  return s;
}

Layout layout(const Spec& spec, std::uint64_t seed) {
  const std::int64_t nx = spec.nx, ny = spec.ny;
  const std::size_t n = static_cast<std::size_t>(nx * ny);
  const double L = spec.spacing, W = spec.width(), H = spec.height();
  const double eps2 = (1e-10 * L) * (1e-10 * L);  // merge distance of clip vertices
  const double tol_area = 1e-12 * L * L;           // a notch cut smaller than this is no cut
  const double min_side = 1e-9 * L;                // shortest side that carries a bond

  Layout out;
  out.points.resize(n);
  out.kept.assign(n, 1);
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i) {
      const std::size_t s = static_cast<std::size_t>(j * nx + i);
      out.points[s] = point(spec, seed, i, j);
      for (const Notch& no : spec.notches)
        if (in_slot(spec, no, out.points[s].x, out.points[s].y, true)) out.kept[s] = 0;
    }

  // Delaunay neighbours of every kept point, as sorted lists (CSR).
  std::vector<std::size_t> start(n + 1, 0);
  std::vector<std::uint32_t> adj;
  {
    std::vector<std::pair<K::Point_2, std::uint32_t>> pts;
    pts.reserve(n);
    for (std::size_t s = 0; s < n; ++s)
      if (out.kept[s]) pts.emplace_back(K::Point_2(out.points[s].x, out.points[s].y), static_cast<std::uint32_t>(s));
    Delaunay dt;
    dt.insert(pts.begin(), pts.end());  // spatially sorted inside CGAL; the info keeps the site
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    edges.reserve(3 * pts.size());
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
      const std::uint32_t a = e->first->vertex(Delaunay::cw(e->second))->info();
      const std::uint32_t b = e->first->vertex(Delaunay::ccw(e->second))->info();
      edges.emplace_back(a, b);
    }
    for (auto& e : edges) ++start[e.first + 1], ++start[e.second + 1];
    for (std::size_t s = 0; s < n; ++s) start[s + 1] += start[s];
    adj.resize(start[n]);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (auto& e : edges) adj[fill[e.first]++] = e.second, adj[fill[e.second]++] = e.first;
    for (std::size_t s = 0; s < n; ++s)
      std::sort(adj.begin() + static_cast<std::ptrdiff_t>(start[s]), adj.begin() + static_cast<std::ptrdiff_t>(start[s + 1]));
  }

  std::vector<NotchPlanes> np;
  for (std::size_t k = 0; k < spec.notches.size(); ++k) np.push_back(planes(spec, k));

  // Pre-notch common side of each site with its upper lattice neighbours (for Stats).
  std::vector<double> side(3 * n, 0.0);
  std::vector<std::size_t> first(n + 1, 0);  // pieces of site s: [first[s], first[s + 1])
  out.pieces.reserve(n + n / 8);
  Poly poly, tmp, inside, cut, a_piece, b_piece;
  std::vector<Poly> pieces, next;
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i) {
      const std::size_t s = static_cast<std::size_t>(j * nx + i);
      first[s] = out.pieces.size();
      if (!out.kept[s]) continue;
      const Vec2 o = out.points[s];
      poly.v = {{-o.x, -o.y}, {W - o.x, -o.y}, {W - o.x, H - o.y}, {-o.x, H - o.y}};
      poly.l = {kBottom, kRight, kTop, kLeft};
      for (std::size_t k = start[s]; k < start[s + 1]; ++k) {
        const Vec2 q = out.points[adj[k]];
        const double dx = q.x - o.x, dy = q.y - o.y;
        const Half bis{dx, dy, 0.5 * (dx * dx + dy * dy), static_cast<std::int64_t>(adj[k])};
        if (clip(poly, bis, o, eps2, tmp, true)) poly.swap(tmp);
        if (poly.v.size() < 3)
          throw std::runtime_error("random_lattice: the Voronoi cell of site " + std::to_string(s) + " degenerated");
      }
      std::int64_t up[3];
      const int nu = upper_neighbours(spec, i, j, up);
      for (int u = 0; u < nu; ++u) {
        if (up[u] < 0) continue;
        const std::size_t m = poly.v.size();
        for (std::size_t k = 0; k < m; ++k)
          if (poly.l[k] == up[u])
            side[3 * s + u] += std::hypot(poly.v[(k + 1) % m].x - poly.v[k].x, poly.v[(k + 1) % m].y - poly.v[k].y);
      }

      // Notch cuts, notch by notch, on every piece so far.
      pieces.assign(1, poly);
      for (std::size_t k = 0; k < np.size(); ++k) {
        next.clear();
        for (const Poly& P : pieces) {
          clip_to(P, np[k].below, o, eps2, inside);
          if (!inside.v.empty()) clip_to(Poly(inside), np[k].low.flip(), o, eps2, inside);
          if (!inside.v.empty()) clip_to(Poly(inside), np[k].high.flip(), o, eps2, inside);
          const double a_in = area(inside);
          if (a_in <= tol_area) {
            next.push_back(P);
            continue;
          }
          const double a_rest = area(P) - a_in;
          bool convex = false;
          for (const Half* hp : {&np[k].beyond, &np[k].low, &np[k].high}) {
            clip_to(P, *hp, o, eps2, cut);
            if (std::fabs(area(cut) - a_rest) <= tol_area) {
              if (area(cut) > tol_area) next.push_back(cut);
              convex = true;
              break;
            }
          }
          if (convex) continue;
          clip_to(P, np[k].beyond, o, eps2, cut);
          if (area(cut) > tol_area) next.push_back(cut);
          for (const Half* hp : {&np[k].low, &np[k].high}) {
            clip_to(P, *hp, o, eps2, a_piece);
            if (a_piece.v.empty()) continue;
            clip_to(a_piece, np[k].below, o, eps2, b_piece);
            if (area(b_piece) > tol_area) next.push_back(b_piece);
          }
        }
        pieces.swap(next);
      }
      if (pieces.size() > 1) ++out.stats.split_cells;
      for (Poly& P : pieces) {
        for (Vec2& v : P.v) v.x += o.x, v.y += o.y;
        drop_straight(P);
        if (P.v.size() < 3)
          throw std::runtime_error("random_lattice: a particle of site " + std::to_string(s) +
                                   " has fewer than 3 vertices left after removing collinear ones");
        Piece piece;
        piece.site = s;
        piece.origin = o;
        piece.v = std::move(P.v);
        piece.label = std::move(P.l);
        out.pieces.push_back(std::move(piece));
      }
    }
  first[n] = out.pieces.size();

  // Bonds: pieces of one cell along the notch lines, then the lattice pairs.
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i) {
      const std::size_t s = static_cast<std::size_t>(j * nx + i);
      if (!out.kept[s]) continue;
      for (std::size_t a = first[s]; a < first[s + 1]; ++a)
        for (std::size_t b = a + 1; b < first[s + 1]; ++b) {
          double w = 0;
          for (std::size_t k = 0; k < spec.notches.size(); ++k)
            for (int t = 0; t < 3; ++t)
              w += shared(out.pieces[a], notch_label(k, t), out.pieces[b], notch_label(k, t));
          if (w > min_side) out.bonds.push_back(Bond{a, b, w});
        }
      std::int64_t up[3];
      const int nu = upper_neighbours(spec, i, j, up);
      for (int u = 0; u < nu; ++u) {
        if (up[u] < 0 || !out.kept[static_cast<std::size_t>(up[u])]) continue;
        const std::size_t q = static_cast<std::size_t>(up[u]);
        ++out.stats.lattice_pairs;
        bool bonded = false;
        for (std::size_t a = first[s]; a < first[s + 1]; ++a)
          for (std::size_t b = first[q]; b < first[q + 1]; ++b) {
            const double w = shared(out.pieces[a], static_cast<std::int64_t>(q), out.pieces[b], static_cast<std::int64_t>(s));
            if (w > min_side) out.bonds.push_back(Bond{a, b, w}), bonded = true;
          }
        if (bonded) ++out.stats.bonded_pairs;
        else if (side[3 * s + u] > min_side) ++out.stats.cut_by_notches;
        else ++out.stats.pairs_without_common_side;
      }
    }
  return out;
}

// Leaves out the notch-cut pieces below spec.min_piece_area (Spec's comment says
// why) and the bonds that end on them; the others keep their order.
void drop_slivers(const Spec& spec, Layout& lay) {
  const double min_area = spec.min_piece_area * spec.spacing * spec.spacing;
  if (!(min_area > 0)) return;
  std::vector<std::size_t> index(lay.pieces.size());
  std::vector<Piece> kept;
  kept.reserve(lay.pieces.size());
  for (std::size_t k = 0; k < lay.pieces.size(); ++k) {
    Piece& p = lay.pieces[k];
    const bool notched = std::any_of(p.label.begin(), p.label.end(), [](std::int64_t l) { return l <= notch_label(0, 0); });
    const double a = area(Poly{p.v, p.label});
    if (notched && a < min_area) {
      index[k] = std::numeric_limits<std::size_t>::max();
      ++lay.stats.dropped_pieces;
      lay.stats.dropped_area += a;
      continue;
    }
    index[k] = kept.size();
    kept.push_back(std::move(p));
  }
  lay.pieces.swap(kept);
  if (lay.stats.dropped_pieces == 0) return;
  std::vector<Bond> bonds;
  bonds.reserve(lay.bonds.size());
  for (const Bond& b : lay.bonds) {
    if (index[b.a] == std::numeric_limits<std::size_t>::max() || index[b.b] == std::numeric_limits<std::size_t>::max())
      continue;
    bonds.push_back(Bond{index[b.a], index[b.b], b.width});
  }
  lay.bonds.swap(bonds);
}

Stats generate(const Spec& spec, std::uint64_t seed, GeneratedModel& m, const std::string& family) {
  Layout lay = layout(spec, seed);
  drop_slivers(spec, lay);
  const std::size_t n = lay.pieces.size();
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("random_lattice: " + std::to_string(n) + " particles exceed 32-bit indices");
  std::size_t nv = 0;
  for (const Piece& p : lay.pieces) nv += p.v.size();
  if (nv > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("random_lattice: " + std::to_string(nv) +
                             " polygon vertices exceed the state's 32-bit offsets; make nx · ny smaller");
  auto& P = m.particles;
  P.has_rotations = true;
  P.has_polygons = true;
  P.resize(n);
  P.vertex_x.clear();
  P.vertex_y.clear();
  P.vertex_x.reserve(nv);
  P.vertex_y.reserve(nv);
  for (std::size_t k = 0; k < n; ++k) {
    const Piece& p = lay.pieces[k];
    set_polygon(P, k, p.v, spec.density);
    std::uint32_t g = 0;
    for (std::int64_t l : p.label) {
      if (l == kLeft) g |= 1u;
      if (l == kRight) g |= 2u;
      if (l == kBottom) g |= 4u;
      if (l == kTop) g |= 8u;
    }
    P.group[k] = g;
  }
  std::size_t fam = 0;
  while (fam < m.families.size() && m.families[fam] != family) ++fam;
  if (fam == m.families.size()) m.families.push_back(family);
  m.bonds.reserve(m.bonds.size() + lay.bonds.size());
  for (const Bond& b : lay.bonds) {
    GeneratedBond g{};
    g.i = static_cast<std::uint32_t>(b.a);
    g.j = static_cast<std::uint32_t>(b.b);
    g.family = static_cast<std::uint16_t>(fam);
    g.width = b.width;
    m.bonds.push_back(g);
  }
  m.section_x = spec.height();
  m.section_y = spec.width();
  m.group_names = {"left", "right", "bottom", "top"};
  return lay.stats;
}

}  // namespace fracdem::random_lattice
