// The vectorizable random lattice (models/random_lattice, docs/physics.md "Random
// lattice of Voronoi polygons").
//
// Geometry, checked against an independent construction: the test clips the outline
// by the bisectors of the point and EVERY other kept point (brute force, no CGAL),
// which is the Voronoi cell by definition; each particle must lie in its site's
// brute-force cell, and the pieces of a cell must add up to the cell minus the
// slots. On top: convex counter-clockwise particles, no overlaps (fracdem's convex
// overlap on every pair whose bounding circles meet, and against every slot), areas
// adding up to the outline minus the slots, each point inside its cell, bonds only
// between lattice neighbours or pieces of one cell, and exactly where two such
// particles share a side found geometrically (collinear opposite edges), with that
// side as width; the common side computed from both cells agrees. At a = 0 the
// regular cells and widths; the bonded set of the square lattice is complete for
// a ≤ 0.5 (measured over seeds); the same seed gives the same lattice; scenes build
// through the harness and bad notches are refused naming the key.
//
// Tolerances, with L = L_c: coordinates are sums of a few numbers of size L and
// nx L, so rounding is ~1e-15 L; the generator merges clip vertices closer than
// 1e-10 L and ignores notch cuts below 1e-12 L² (documented in random_lattice.cpp),
// which bounds the area and position errors the tests allow (stated at each check).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "fracdem/convex_overlap.hpp"
#include "fracdem/polygon.hpp"
#include "fracdem/random.hpp"
#include "harness.hpp"
#include "random_lattice/random_lattice.hpp"

namespace {

namespace rl = fracdem::random_lattice;
using fracdem::Vec2;

rl::Spec make(bool hex, std::int64_t nx, std::int64_t ny, double a, double L = 1.0,
              std::vector<rl::Notch> notches = {}) {
  rl::Spec s;
  s.hexagonal = hex;
  s.nx = nx;
  s.ny = ny;
  s.spacing = L;
  s.disorder = a;
  s.density = 2.0;
  s.notches = std::move(notches);
  return s;
}

double area(const std::vector<Vec2>& v) { return fracdem::polygon_geometry(v.data(), v.size()).area; }

// Keeps d · q ≤ h of a convex polygon (plain Sutherland–Hodgman, no labels).
std::vector<Vec2> clip(const std::vector<Vec2>& in, double dx, double dy, double h) {
  std::vector<Vec2> out;
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = in[k], b = in[(k + 1) % n];
    const double fa = dx * a.x + dy * a.y - h, fb = dx * b.x + dy * b.y - h;
    if (fa <= 0) out.push_back(a);
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      const double t = fa / (fa - fb);
      out.push_back(Vec2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

std::vector<Vec2> rect(double x0, double x1, double y0, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// The slot of a notch as a rectangle.
std::vector<Vec2> slot(const rl::Spec& s, const rl::Notch& n) {
  const double s0 = n.at - 0.5 * n.width, s1 = n.at + 0.5 * n.width, W = s.width(), H = s.height();
  switch (n.edge) {
    case 0: return rect(s0, s1, 0, n.depth);
    case 1: return rect(s0, s1, H - n.depth, H);
    case 2: return rect(0, n.depth, s0, s1);
    default: return rect(W - n.depth, W, s0, s1);
  }
}

double intersection_area(const std::vector<Vec2>& p, const std::vector<Vec2>& r) {
  std::vector<Vec2> q = p;
  for (std::size_t k = 0; k < r.size() && q.size() >= 3; ++k) {
    const Vec2 a = r[k], b = r[(k + 1) % r.size()];
    const double nx = b.y - a.y, ny = -(b.x - a.x);  // outward normal of a CCW polygon
    q = clip(q, nx, ny, nx * a.x + ny * a.y);
  }
  return q.size() >= 3 ? area(q) : 0.0;
}

// Brute-force Voronoi cell of point s within the outline: clipped by every other kept point.
std::vector<Vec2> brute_cell(const rl::Spec& spec, const rl::Layout& lay, std::size_t s) {
  std::vector<Vec2> c = rect(0, spec.width(), 0, spec.height());
  const Vec2 p = lay.points[s];
  for (std::size_t q = 0; q < lay.points.size(); ++q) {
    if (q == s || !lay.kept[q]) continue;
    const double dx = lay.points[q].x - p.x, dy = lay.points[q].y - p.y;
    c = clip(c, dx, dy, dx * p.x + dy * p.y + 0.5 * (dx * dx + dy * dy));
  }
  return c;
}

// Signed distance of q inside the convex CCW polygon (> 0 inside).
double inside_distance(const std::vector<Vec2>& v, Vec2 q) {
  double d = 1e300;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 a = v[k], b = v[(k + 1) % v.size()];
    const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
    d = std::min(d, (ex * (q.y - a.y) - ey * (q.x - a.x)) / len);
  }
  return d;
}

// Lattice neighbour pairs (lower index first), as the header of random_lattice.cpp defines them.
std::set<std::pair<std::size_t, std::size_t>> lattice_pairs(const rl::Spec& s) {
  std::set<std::pair<std::size_t, std::size_t>> out;
  auto id = [&](std::int64_t i, std::int64_t j) { return static_cast<std::size_t>(j * s.nx + i); };
  for (std::int64_t j = 0; j < s.ny; ++j)
    for (std::int64_t i = 0; i < s.nx; ++i) {
      std::vector<std::pair<std::int64_t, std::int64_t>> nb{{i + 1, j}};
      if (!s.hexagonal) nb.push_back({i, j + 1});
      else if (j % 2 == 0) nb.push_back({i - 1, j + 1}), nb.push_back({i, j + 1});
      else nb.push_back({i, j + 1}), nb.push_back({i + 1, j + 1});
      for (auto [ii, jj] : nb)
        if (ii >= 0 && ii < s.nx && jj < s.ny) out.insert({id(i, j), id(ii, jj)});
    }
  return out;
}

// Length of the common boundary of two convex polygons found geometrically: edges
// running opposite ways on one line (both ends within tol of the other's line).
double common_side(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tol) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Vec2 a0 = a[k], a1 = a[(k + 1) % a.size()];
    const double ux = a1.x - a0.x, uy = a1.y - a0.y, len = std::hypot(ux, uy);
    for (std::size_t q = 0; q < b.size(); ++q) {
      const Vec2 b0 = b[q], b1 = b[(q + 1) % b.size()];
      const double d0 = (ux * (b0.y - a0.y) - uy * (b0.x - a0.x)) / len;
      const double d1 = (ux * (b1.y - a0.y) - uy * (b1.x - a0.x)) / len;
      if (std::fabs(d0) > tol || std::fabs(d1) > tol) continue;
      const double t0 = ((b0.x - a0.x) * ux + (b0.y - a0.y) * uy) / len;
      const double t1 = ((b1.x - a0.x) * ux + (b1.y - a0.y) * uy) / len;
      if (t1 >= t0) continue;  // same direction: not the other side of this edge
      s += std::max(0.0, std::min(len, t0) - std::max(0.0, t1));
    }
  }
  return s;
}

std::vector<Vec2> edge_labelled(const rl::Piece& p, std::int64_t label) {
  for (std::size_t k = 0; k < p.v.size(); ++k)
    if (p.label[k] == label) return {p.v[k], p.v[(k + 1) % p.v.size()]};
  return {};
}

double material_area(const rl::Spec& s) {
  double a = s.width() * s.height();
  for (const auto& n : s.notches) a -= n.depth * n.width;
  return a;
}

// Everything a layout must satisfy (see the file comment).
void check_layout(const rl::Spec& spec, std::uint64_t seed, const std::string& what) {
  SCOPED_TRACE(what);
  const rl::Layout lay = rl::layout(spec, seed);
  const double L = spec.spacing, A = material_area(spec);
  const auto pairs = lattice_pairs(spec);

  // Particles: convex, counter-clockwise, inside the outline, clear of the slots.
  double sum = 0;
  std::vector<std::vector<std::size_t>> of_site(lay.points.size());
  for (std::size_t k = 0; k < lay.pieces.size(); ++k) {
    const auto& p = lay.pieces[k];
    ASSERT_GE(p.v.size(), 3u);
    ASSERT_EQ(p.label.size(), p.v.size());
    for (std::size_t q = 0; q < p.v.size(); ++q) {
      const Vec2 a = p.v[q], b = p.v[(q + 1) % p.v.size()], c = p.v[(q + 2) % p.v.size()];
      ASSERT_GT((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x), 0.0) << "piece " << k << " not strictly convex";
      // Outline: rounding only (1e-12 L).
      EXPECT_GE(a.x, -1e-12 * L);
      EXPECT_LE(a.x, spec.width() + 1e-12 * L);
      EXPECT_GE(a.y, -1e-12 * L);
      EXPECT_LE(a.y, spec.height() + 1e-12 * L);
    }
    const double ak = area(p.v);
    ASSERT_GT(ak, 0.0);
    sum += ak;
    // A slot may cut away at most the ignored slivers (≤ 1e-12 L² per cut).
    for (const auto& n : spec.notches) EXPECT_LE(intersection_area(p.v, slot(spec, n)), 2e-12 * L * L) << k;
    const auto g = fracdem::polygon_geometry(p.v.data(), p.v.size());
    EXPECT_TRUE(spec.in_material(g.cx, g.cy)) << "centre of piece " << k << " in a slot";
    of_site[p.site].push_back(k);
  }
  // Areas add up to the material: the slivers and vertex merges above change it by
  // < 1e-10 L² per cell, far below 1e-9 of the total.
  EXPECT_NEAR(sum, A, 1e-9 * A);

  // No two particles overlap (interiors): bounding circles first, then the exact
  // convex overlap; touching neighbours give area 0 up to rounding (1e-12 L²).
  std::vector<double> cx(lay.pieces.size()), cy(lay.pieces.size()), r(lay.pieces.size());
  for (std::size_t k = 0; k < lay.pieces.size(); ++k) {
    const auto g = fracdem::polygon_geometry(lay.pieces[k].v.data(), lay.pieces[k].v.size());
    cx[k] = g.cx, cy[k] = g.cy, r[k] = g.circumradius;
  }
  double worst = 0;
  for (std::size_t a = 0; a < lay.pieces.size(); ++a)
    for (std::size_t b = a + 1; b < lay.pieces.size(); ++b) {
      if (std::hypot(cx[a] - cx[b], cy[a] - cy[b]) > r[a] + r[b]) continue;
      std::vector<double> ax, ay, bx, by;
      for (auto& v : lay.pieces[a].v) ax.push_back(v.x), ay.push_back(v.y);
      for (auto& v : lay.pieces[b].v) bx.push_back(v.x), by.push_back(v.y);
      fracdem::ConvexOverlap o;
      if (fracdem::convex_overlap(ax.data(), ay.data(), ax.size(), bx.data(), by.data(), bx.size(), cx[a], cy[a], cx[b],
                                  cy[b], o))
        worst = std::max(worst, o.area);
    }
  EXPECT_LE(worst, 1e-12 * L * L);

  // Each cell against the brute-force Voronoi cell: its pieces lie in it (vertices
  // within 1e-9 L: merged vertices move by ≤ 1e-10 L), add up to it minus the slots
  // (1e-10 L²), and one of them holds the point.
  for (std::size_t s = 0; s < lay.points.size(); ++s) {
    if (!lay.kept[s]) {
      EXPECT_TRUE(of_site[s].empty());
      bool in_slot = false;
      for (const auto& n : spec.notches) in_slot |= inside_distance(slot(spec, n), lay.points[s]) >= 0;
      EXPECT_TRUE(in_slot) << "site " << s << " removed outside every slot";
      continue;
    }
    ASSERT_FALSE(of_site[s].empty()) << "site " << s;
    const auto cell = brute_cell(spec, lay, s);
    double cut = 0;
    for (const auto& n : spec.notches) cut += intersection_area(cell, slot(spec, n));
    double pieces = 0, best = -1e300;
    for (std::size_t k : of_site[s]) {
      pieces += area(lay.pieces[k].v);
      for (const Vec2& v : lay.pieces[k].v) EXPECT_GE(inside_distance(cell, v), -1e-9 * L) << "site " << s;
      best = std::max(best, inside_distance(lay.pieces[k].v, lay.points[s]));
      EXPECT_EQ(lay.pieces[k].origin.x, lay.points[s].x);
    }
    EXPECT_NEAR(pieces, area(cell) - cut, 1e-10 * L * L) << "site " << s;
    EXPECT_GE(best, -1e-12 * L) << "the point of site " << s << " is in none of its pieces";
  }

  // Bonds: between lattice neighbours or pieces of one cell; width > 1e-9 L.
  std::map<std::pair<std::size_t, std::size_t>, double> bonded;
  for (const auto& b : lay.bonds) {
    ASSERT_LT(b.a, lay.pieces.size());
    ASSERT_LT(b.b, lay.pieces.size());
    std::size_t sa = lay.pieces[b.a].site, sb = lay.pieces[b.b].site;
    if (sa > sb) std::swap(sa, sb);
    EXPECT_TRUE(sa == sb || pairs.count({sa, sb})) << "bond between sites " << sa << " and " << sb;
    EXPECT_GT(b.width, 1e-9 * L);
    EXPECT_TRUE(bonded.emplace(std::minmax(b.a, b.b), b.width).second) << "two bonds on one pair";
  }
  // ... exactly where the particles share a side (geometrically, lines within 1e-9 L),
  // with that side as width to 1e-9 L; pairs near the 1e-9 L threshold are skipped.
  std::size_t checked = 0, skipped = 0;
  for (std::size_t a = 0; a < lay.pieces.size(); ++a)
    for (std::size_t b = a + 1; b < lay.pieces.size(); ++b) {
      std::size_t sa = lay.pieces[a].site, sb = lay.pieces[b].site;
      if (sa > sb) std::swap(sa, sb);
      if (sa != sb && !pairs.count({sa, sb})) continue;
      if (std::hypot(cx[a] - cx[b], cy[a] - cy[b]) > r[a] + r[b] + 1e-9 * L) {
        EXPECT_FALSE(bonded.count({a, b}));
        continue;
      }
      const double g = common_side(lay.pieces[a].v, lay.pieces[b].v, 1e-9 * L);
      const auto it = bonded.find({a, b});
      if (g > 1e-10 * L && g < 1e-8 * L) {
        skipped += it != bonded.end();
        continue;
      }
      if (g >= 1e-8 * L) {
        ++checked;
        ASSERT_NE(it, bonded.end()) << "pieces " << a << ", " << b << " share " << g << " but are not bonded";
        EXPECT_NEAR(it->second, g, 1e-9 * L);
      } else {
        EXPECT_EQ(it, bonded.end()) << "pieces " << a << ", " << b << " are bonded without a common side";
      }
    }
  EXPECT_EQ(checked + skipped, lay.bonds.size());

  // The outline sides are covered by edges with their labels, less the slots' mouths
  // (vertex merges move ends by ≤ 1e-10 L).
  double side_len[4] = {spec.height(), spec.height(), spec.width(), spec.width()}, found[4] = {0, 0, 0, 0};
  for (const auto& n : spec.notches) side_len[n.edge <= 1 ? 2 + n.edge : n.edge - 2] -= n.width;
  const std::int64_t codes[4] = {rl::kLeft, rl::kRight, rl::kBottom, rl::kTop};
  for (const auto& p : lay.pieces)
    for (std::size_t k = 0; k < p.v.size(); ++k)
      for (int c = 0; c < 4; ++c)
        if (p.label[k] == codes[c])
          found[c] += std::hypot(p.v[(k + 1) % p.v.size()].x - p.v[k].x, p.v[(k + 1) % p.v.size()].y - p.v[k].y);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(found[c], side_len[c], 1e-9 * L) << "outline side " << c;

  // The common side from both cells (unsplit cells): A's edge labelled B is B's
  // edge labelled A reversed, to 1e-12 L (different bisector intersections, rounding).
  for (const auto& b : lay.bonds) {
    const auto &pa = lay.pieces[b.a], &pb = lay.pieces[b.b];
    if (pa.site == pb.site || of_site[pa.site].size() != 1 || of_site[pb.site].size() != 1) continue;
    const auto ea = edge_labelled(pa, static_cast<std::int64_t>(pb.site));
    const auto eb = edge_labelled(pb, static_cast<std::int64_t>(pa.site));
    ASSERT_EQ(ea.size(), 2u);
    ASSERT_EQ(eb.size(), 2u);
    if (spec.notches.empty()) {  // no slot line can have shortened one of them
      EXPECT_NEAR(ea[0].x, eb[1].x, 1e-12 * L);
      EXPECT_NEAR(ea[0].y, eb[1].y, 1e-12 * L);
      EXPECT_NEAR(ea[1].x, eb[0].x, 1e-12 * L);
      EXPECT_NEAR(ea[1].y, eb[0].y, 1e-12 * L);
      EXPECT_NEAR(b.width, std::hypot(ea[1].x - ea[0].x, ea[1].y - ea[0].y), 1e-12 * L);
    }
  }

  // Stats agree with what was built.
  std::size_t kept_pairs = 0;
  for (auto [sa, sb] : pairs) kept_pairs += lay.kept[sa] && lay.kept[sb];
  EXPECT_EQ(lay.stats.lattice_pairs, kept_pairs);
  EXPECT_EQ(lay.stats.bonded_pairs + lay.stats.pairs_without_common_side + lay.stats.cut_by_notches, kept_pairs);
  std::set<std::pair<std::size_t, std::size_t>> bonded_sites;
  std::size_t split = 0;
  for (const auto& b : lay.bonds)
    if (lay.pieces[b.a].site != lay.pieces[b.b].site)
      bonded_sites.insert(std::minmax(lay.pieces[b.a].site, lay.pieces[b.b].site));
  for (const auto& v : of_site) split += v.size() > 1;
  EXPECT_EQ(lay.stats.bonded_pairs, bonded_sites.size());
  EXPECT_EQ(lay.stats.split_cells, split);
  if (spec.notches.empty()) {
    EXPECT_EQ(lay.stats.cut_by_notches, 0u);
  }
}

std::vector<rl::Notch> some_notches(const rl::Spec& s) {
  const double W = s.width(), H = s.height(), L = s.spacing;
  return {rl::Notch{0.5 * W + 0.13 * L, 0.4 * H, 0.3 * L, 0},  // narrow, deep, at the bottom: splits cells
          rl::Notch{0.3 * W, 0.2 * H, 1.7 * L, 1},             // wide, at the top
          rl::Notch{0.55 * H, 1.3 * L, 0.61 * L, 2},           // left
          rl::Notch{0.25 * H, 0.9 * L, 2.2 * L, 3}};           // right
}

}  // namespace

TEST(RandomLattice, RegularSquaresAtZeroDisorder) {
  const double L = 1.5;
  const rl::Spec s = make(false, 6, 5, 0.0, L);
  const rl::Layout lay = rl::layout(s, 3);
  ASSERT_EQ(lay.pieces.size(), 30u);
  for (std::size_t k = 0; k < lay.pieces.size(); ++k) {
    const auto& p = lay.pieces[k];
    ASSERT_EQ(p.v.size(), 4u) << k;  // the diagonal bisectors through the corners leave no edge
    EXPECT_NEAR(area(p.v), L * L, 1e-12 * L * L);
    for (std::size_t q = 0; q < 4; ++q)
      EXPECT_NEAR(std::hypot(p.v[(q + 1) % 4].x - p.v[q].x, p.v[(q + 1) % 4].y - p.v[q].y), L, 1e-12 * L);
  }
  EXPECT_EQ(lay.bonds.size(), 5u * 5 + 6 * 4);
  for (const auto& b : lay.bonds) EXPECT_NEAR(b.width, L, 1e-12 * L);
  EXPECT_EQ(lay.stats.pairs_without_common_side, 0u);
  check_layout(s, 3, "square a = 0");
}

TEST(RandomLattice, RegularHexagonsAtZeroDisorder) {
  const double L = 0.7, side = L / std::sqrt(3.0), h = L * std::sqrt(3.0) / 2;
  const rl::Spec s = make(true, 7, 6, 0.0, L);
  EXPECT_NEAR(s.width(), 7.5 * L, 1e-15);
  EXPECT_NEAR(s.height(), 6 * h, 1e-15);
  const rl::Layout lay = rl::layout(s, 3);
  ASSERT_EQ(lay.pieces.size(), 42u);
  // Regular: sites away from the ends of their row and from the bottom and top rows.
  std::vector<bool> regular(lay.pieces.size());
  std::size_t interior = 0;
  for (std::size_t k = 0; k < lay.pieces.size(); ++k) {
    const auto& p = lay.pieces[k];
    const std::size_t i = p.site % 7, j = p.site / 7;
    const bool end = i == 0 || i == 6, row = j == 0 || j == 5;
    regular[k] = !end && !row;
    if (regular[k]) {
      ++interior;
      ASSERT_EQ(p.v.size(), 6u) << k;
      EXPECT_NEAR(area(p.v), L * h, 1e-12 * L * L);  // (√3/2) L²
      for (std::size_t q = 0; q < 6; ++q)
        EXPECT_NEAR(std::hypot(p.v[(q + 1) % 6].x - p.v[q].x, p.v[(q + 1) % 6].y - p.v[q].y), side, 1e-12 * L);
    } else if (!end) {
      // Bottom and top rows: the pointed end gives way to vertical sides down (up)
      // to the outline, h/2 from the site: a pentagon, of the same area L h.
      EXPECT_EQ(p.v.size(), 5u) << k;
      EXPECT_NEAR(area(p.v), L * h, 1e-12 * L * L) << k;
    }
  }
  EXPECT_EQ(interior, 4u * 5);
  // Every 6-neighbour pair shares a side; between two regular cells it is a hexagon side.
  EXPECT_EQ(lay.bonds.size(), 6u * 6 + 13 * 5);
  EXPECT_EQ(lay.stats.pairs_without_common_side, 0u);
  for (const auto& b : lay.bonds) {
    if (regular[b.a] && regular[b.b]) {
      EXPECT_NEAR(b.width, side, 1e-12 * L);
    } else {
      EXPECT_GE(b.width, side - 1e-12 * L);  // border cells keep full sides; at the ends they grow
    }
  }
  check_layout(s, 3, "hexagonal a = 0");
}

TEST(RandomLattice, TilesTheSpecimenForAnyDisorderSeedAndNotches) {
  for (bool hex : {false, true})
    for (double a : {0.3, 0.8, 1.0})
      for (std::uint64_t seed : {1u, 2u, 17u})
        for (int with : {0, 1, 4}) {
          rl::Spec s = make(hex, 11, 9, a, 0.5);
          const auto all = some_notches(s);
          s.notches.assign(all.begin(), all.begin() + with);
          check_layout(s, seed,
                       std::string(hex ? "hexagonal" : "square") + " a = " + std::to_string(a) +
                           " seed " + std::to_string(seed) + " notches " + std::to_string(with));
        }
}

TEST(RandomLattice, SmallLatticesAndOneRow) {
  for (bool hex : {false, true})
    for (double a : {0.0, 0.8})
      for (auto [nx, ny] : {std::pair<int, int>{1, 1}, {1, 4}, {5, 1}, {2, 2}})
        check_layout(make(hex, nx, ny, a), 4, std::to_string(nx) + "x" + std::to_string(ny) + " a " + std::to_string(a));
}

TEST(RandomLattice, PointsFollowTheDocumentedDraws) {
  // Square: the draws of random_polygons, uniform in the square of side a L centred on the site.
  const double L = 2.0, a = 0.8;
  const rl::Layout sq = rl::layout(make(false, 5, 4, a, L), 9);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) {
      const std::size_t p = static_cast<std::size_t>(j * 5 + i);
      EXPECT_EQ(sq.points[p].x, (i + 0.5) * L + 0.5 * a * L * (2 * fracdem::uniform01(9, p, 0) - 1));
      EXPECT_EQ(sq.points[p].y, (j + 0.5) * L + 0.5 * a * L * (2 * fracdem::uniform01(9, p, 1) - 1));
    }
  // Hexagonal: inside the regular hexagon of inradius a L/2 about the site, and
  // spread over it (the extreme offsets reach 80 % of the reach along x and y).
  const rl::Layout hx = rl::layout(make(true, 40, 40, a, L), 9);
  const double r = 0.5 * a * L, h = L * std::sqrt(3.0) / 2;
  double mx = 0, my = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      const Vec2 p = hx.points[static_cast<std::size_t>(j * 40 + i)];
      const double dx = p.x - (i + 0.5 + (j % 2 ? 0.5 : 0.0)) * L, dy = p.y - (j + 0.5) * h;
      EXPECT_LE(std::fabs(dx), r * (1 + 1e-12));
      EXPECT_LE(0.5 * std::fabs(dx) + 0.5 * std::sqrt(3.0) * std::fabs(dy), r * (1 + 1e-12));
      EXPECT_GT(p.y, 0.0);  // the hexagon's corners past the outline are rejected
      EXPECT_LT(p.y, 40 * h);
      mx = std::max(mx, std::fabs(dx)), my = std::max(my, std::fabs(dy));
    }
  EXPECT_GT(mx, 0.8 * r);
  EXPECT_GT(my, 0.8 * 2 * r / std::sqrt(3.0));
}

TEST(RandomLattice, SquareLatticeBondsEveryPairUpToHalfDisorder) {
  // Measured, not proved: over 40 seeds of a 40 × 40 lattice (124 800 pairs) no
  // lattice pair of the square lattice loses its common side at a ≤ 0.5 (over 10
  // seeds of 100 × 100 the first losses come at a = 0.6, 9 of 198 000 pairs). At
  // large a another cell cuts between two neighbours; the fractions (10 seeds of
  // 100 × 100, printed for the record) were 1.20 % (square, a = 0.8), 6.25 % (1.0),
  // 5.24 % (hexagonal, 0.8) and 11.8 % (1.0); the bands below, about ±30 % around
  // them, catch a change of construction, not the seed-to-seed scatter (≈ 2 %).
  for (double a : {0.3, 0.5}) {
    std::size_t lost = 0, pairs = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const rl::Layout lay = rl::layout(make(false, 40, 40, a), seed);
      lost += lay.stats.pairs_without_common_side;
      pairs += lay.stats.lattice_pairs;
      EXPECT_EQ(lay.stats.bonded_pairs, lay.stats.lattice_pairs);
      EXPECT_EQ(lay.bonds.size(), lay.stats.lattice_pairs);
    }
    EXPECT_EQ(pairs, 40u * 2 * 39 * 40);
    EXPECT_EQ(lost, 0u) << "a = " << a;
  }
  struct Case {
    bool hex;
    double a, low, high;  // expected band of the lost fraction
  };
  for (const Case c : {Case{false, 0.8, 0.008, 0.016}, Case{false, 1.0, 0.045, 0.08}, Case{true, 0.8, 0.04, 0.065},
                       Case{true, 1.0, 0.09, 0.15}}) {
    std::size_t lost = 0, pairs = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const rl::Layout lay = rl::layout(make(c.hex, 100, 100, c.a), seed);
      lost += lay.stats.pairs_without_common_side;
      pairs += lay.stats.lattice_pairs;
      EXPECT_EQ(lay.bonds.size(), lay.stats.bonded_pairs);
      EXPECT_EQ(lay.stats.bonded_pairs + lay.stats.pairs_without_common_side, lay.stats.lattice_pairs);
    }
    const double f = static_cast<double>(lost) / static_cast<double>(pairs);
    std::printf("%s a = %.1f: %zu of %zu lattice pairs (%.3g %%) without common side\n",
                c.hex ? "hexagonal cells" : "square lattice", c.a, lost, pairs, 100 * f);
    EXPECT_GT(f, c.low) << c.a;
    EXPECT_LT(f, c.high) << c.a;
  }
}

TEST(RandomLattice, NotchSplitsCellsIntoBondedConvexPieces) {
  // A narrow slot (0.3 L) whose tip corners fall inside cells: those cells are split;
  // check_layout checks the tiling, this test that the split happened and that the
  // pieces are bonded along the tip line.
  std::size_t split = 0, inner = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    rl::Spec s = make(seed % 2 == 0, 12, 10, 0.8);
    s.notches = {rl::Notch{0.5 * s.width() + 0.07, 3.3, 0.3, 0}};
    check_layout(s, seed, "seed " + std::to_string(seed));
    const rl::Layout lay = rl::layout(s, seed);
    split += lay.stats.split_cells;
    std::size_t inner_here = 0;
    for (const auto& b : lay.bonds)
      if (lay.pieces[b.a].site == lay.pieces[b.b].site) {
        ++inner_here;
        // Along the tip line y = depth: both pieces have an edge on it.
        bool on = false;
        for (const Vec2& v : lay.pieces[b.a].v) on |= std::fabs(v.y - 3.3) < 1e-12;
        EXPECT_TRUE(on);
      }
    // A cell holding a corner of the tip is split into a piece beyond the tip and
    // one beside the slot that share the tip line up to the corner: at least one
    // bond inside a cell per seed (cells that merely span the slot below its tip
    // fall into two unbonded pieces).
    EXPECT_GE(inner_here, 1u);
    inner += inner_here;
  }
  EXPECT_GE(split, 8u);  // every seed splits at least one cell here
}

TEST(RandomLattice, SameSeedSameLatticeOtherSeedOther) {
  rl::Spec s = make(true, 9, 8, 0.8);
  s.notches = some_notches(s);
  const rl::Layout a = rl::layout(s, 5), b = rl::layout(s, 5), c = rl::layout(s, 6);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (std::size_t k = 0; k < a.pieces.size(); ++k) {
    ASSERT_EQ(a.pieces[k].v.size(), b.pieces[k].v.size());
    for (std::size_t q = 0; q < a.pieces[k].v.size(); ++q) {
      EXPECT_EQ(a.pieces[k].v[q].x, b.pieces[k].v[q].x);
      EXPECT_EQ(a.pieces[k].v[q].y, b.pieces[k].v[q].y);
    }
    EXPECT_EQ(a.pieces[k].label, b.pieces[k].label);
  }
  ASSERT_EQ(a.bonds.size(), b.bonds.size());
  for (std::size_t k = 0; k < a.bonds.size(); ++k) {
    EXPECT_EQ(a.bonds[k].a, b.bonds[k].a);
    EXPECT_EQ(a.bonds[k].b, b.bonds[k].b);
    EXPECT_EQ(a.bonds[k].width, b.bonds[k].width);
  }
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.points.size(); ++k) differ += a.points[k].x != c.points[k].x;
  EXPECT_EQ(differ, a.points.size());
}

TEST(RandomLattice, GenerateFillsTheModel) {
  rl::Spec s = make(false, 8, 6, 0.8);
  s.notches = {rl::Notch{4.1, 2.5, 0.4, 0}};
  s.min_piece_area = 0;  // every piece of the layout becomes a particle (slivers: the next test)
  fracdem::GeneratedModel m;
  m.families = {"other"};
  const rl::Stats st = rl::generate(s, 11, m, "lattice");
  const rl::Layout lay = rl::layout(s, 11);
  ASSERT_EQ(m.particles.n, lay.pieces.size());
  EXPECT_TRUE(m.particles.has_polygons);
  EXPECT_TRUE(m.particles.has_rotations);
  ASSERT_EQ(m.families.size(), 2u);
  EXPECT_EQ(m.families[1], "lattice");
  ASSERT_EQ(m.bonds.size(), lay.bonds.size());
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    EXPECT_EQ(m.bonds[k].family, 1);
    EXPECT_EQ(m.bonds[k].i, lay.bonds[k].a);
    EXPECT_EQ(m.bonds[k].j, lay.bonds[k].b);
    EXPECT_EQ(m.bonds[k].width, lay.bonds[k].width);
  }
  EXPECT_EQ(st.bonded_pairs, lay.stats.bonded_pairs);
  EXPECT_EQ(m.section_x, s.height());
  EXPECT_EQ(m.section_y, s.width());
  EXPECT_EQ(m.group_names, (std::vector<std::string>{"left", "right", "bottom", "top"}));
  std::size_t in_group[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < m.particles.n; ++k) {
    const auto g = fracdem::polygon_geometry(lay.pieces[k].v.data(), lay.pieces[k].v.size());
    EXPECT_NEAR(m.particles.x[k], g.cx, 1e-12);
    EXPECT_NEAR(m.particles.mass[k], 2.0 * g.area, 1e-12);  // density 2
    EXPECT_NEAR(m.particles.inertia[k], 2.0 * g.polar_moment, 1e-12);
    // Group bits: an edge on that outline side.
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const Vec2& v : lay.pieces[k].v)
      xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    for (int b = 0; b < 4; ++b) in_group[b] += (m.particles.group[k] >> b) & 1u;
    if (m.particles.group[k] & 1u) {
      EXPECT_LT(xmin, 1e-12);
    }
    if (m.particles.group[k] & 2u) {
      EXPECT_GT(xmax, s.width() - 1e-12);
    }
    if (m.particles.group[k] & 4u) {
      EXPECT_LT(ymin, 1e-12);
    }
    if (m.particles.group[k] & 8u) {
      EXPECT_GT(ymax, s.height() - 1e-12);
    }
  }
  // Each group is its labelled edges' particles (check_layout: the labels cover the sides).
  for (int b = 0; b < 4; ++b) {
    std::size_t labelled = 0;
    const std::int64_t code[4] = {rl::kLeft, rl::kRight, rl::kBottom, rl::kTop};
    for (const auto& p : lay.pieces) labelled += std::count(p.label.begin(), p.label.end(), code[b]) > 0;
    EXPECT_EQ(in_group[b], labelled);
    EXPECT_GE(in_group[b], 2u);
  }
}

TEST(RandomLattice, SceneBuildsThroughTheHarness) {
  const std::string scene =
      "fracdem: 1\nseed: 3\n"
      "model: {type: random_lattice, lattice: hexagonal, nx: 10, ny: 8, spacing: 1.0, disorder: 0.8, density: 5000,\n"
      "        notches: [{edge: bottom, at: 5.2, depth: 2.5, width: 0.3}], min_piece_area: 0}\n"
      "bonds: [{type: timoshenko_beam, family: lattice, E: 4.0e7}]\n"
      "integrator: {type: velocity_verlet, dt: 1.0e-6}\n"
      "stop: {max_steps: 1}\n";
  auto b = fracdem::test::build(scene);
  rl::Spec s = make(true, 10, 8, 0.8, 1.0, {rl::Notch{5.2, 2.5, 0.3, 0}});
  s.density = 5000;
  const rl::Layout lay = rl::layout(s, 3);
  EXPECT_EQ(b.world().particles.n, lay.pieces.size());
  ASSERT_EQ(b.world().bonds.size(), 1u);
  EXPECT_EQ(b.world().bonds[0].size(), lay.bonds.size());
  ASSERT_EQ(b.world().bonds[0].width.size(), lay.bonds.size());
  EXPECT_EQ(b.world().group_names, (std::vector<std::string>{"left", "right", "bottom", "top"}));
}

TEST(RandomLattice, BadNotchesAreRefusedNamingTheKey) {
  auto err = [](const std::string& notch, const std::string& more = "") {
    return fracdem::test::build_error(
        "fracdem: 1\nmodel: {type: random_lattice, nx: 10, ny: 4, spacing: 1.0, density: 1" + more +
        ", notches: [" + notch + "]}\n"
        "bonds: [{type: timoshenko_beam, family: lattice, E: 1.0}]\n"
        "integrator: {type: velocity_verlet, dt: 1.0e-3}\nstop: {max_steps: 1}\n");
  };
  std::string e = err("{edge: bottom, at: 5, depth: 4, width: 1}");
  EXPECT_NE(e.find("notches[0].depth"), std::string::npos) << e;
  EXPECT_NE(e.find("expected less than the specimen height 4"), std::string::npos) << e;
  e = err("{edge: left, at: 2, depth: 1, width: 4.5}");
  EXPECT_NE(e.find("notches[0].width"), std::string::npos) << e;
  e = err("{edge: top, at: 9.8, depth: 1, width: 1}");
  EXPECT_NE(e.find("notches[0].at"), std::string::npos) << e;
  EXPECT_NE(e.find("runs off the top edge"), std::string::npos) << e;
  e = err("{edge: bottom, at: 5, depth: 1, width: 1}, {edge: bottom, at: 5.8, depth: 2, width: 1}");
  EXPECT_NE(e.find("notches[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("meets the slot of notches[0]"), std::string::npos) << e;
  e = err("{edge: middle, at: 5, depth: 1, width: 1}");
  EXPECT_NE(e.find("edge"), std::string::npos) << e;
  e = err("{edge: bottom, at: 5, depth: 1, width: 1}", ", disorder: 1.5");
  EXPECT_NE(e.find("disorder"), std::string::npos) << e;
  EXPECT_EQ(err("{edge: bottom, at: 5, depth: 1, width: 1}"), "");
}

// generate() leaves out the pieces a notch cut below min_piece_area (L_c²) and the
// bonds on them; the rest is the layout in its order. Areas: kept + dropped =
// material (1e-9 relative, as the tiling); no kept notch-cut piece is below the bound.
TEST(RandomLattice, GenerateLeavesOutNotchSlivers) {
  std::size_t dropped = 0;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    rl::Spec s = make(false, 30, 12, 0.8);
    s.notches = {rl::Notch{15.0, 5.0, 1.0, 0}, rl::Notch{6.0, 3.0, 0.3, 1}};
    s.min_piece_area = 0.1;
    fracdem::GeneratedModel m;
    const rl::Stats st = rl::generate(s, seed, m, "lattice");
    const rl::Layout lay = rl::layout(s, seed);
    ASSERT_EQ(m.particles.n + st.dropped_pieces, lay.pieces.size());
    dropped += st.dropped_pieces;
    double total = st.dropped_area;
    for (std::size_t k = 0; k < m.particles.n; ++k) {
      std::vector<Vec2> v;
      for (std::size_t q = m.particles.vertex_offset[k]; q < m.particles.vertex_offset[k + 1]; ++q)
        v.push_back({m.particles.x[k] + m.particles.vertex_x[q], m.particles.y[k] + m.particles.vertex_y[q]});
      total += area(v);
    }
    EXPECT_NEAR(total, material_area(s), 1e-9 * material_area(s)) << "seed " << seed;
    std::size_t k = 0;
    for (const auto& p : lay.pieces) {
      const double a = area(p.v);
      const bool notched = std::any_of(p.label.begin(), p.label.end(), [](std::int64_t l) { return l <= rl::notch_label(0, 0); });
      if (notched && a < 0.1) continue;  // left out
      EXPECT_NEAR(m.particles.mass[k], 2.0 * a, 1e-12) << "seed " << seed << " piece " << k;
      ++k;
    }
    EXPECT_EQ(k, m.particles.n);
    for (const auto& b : m.bonds) {
      EXPECT_LT(b.i, m.particles.n);
      EXPECT_LT(b.j, m.particles.n);
    }
  }
  EXPECT_GT(dropped, 0u) << "these notches must cut some sliver";
}
