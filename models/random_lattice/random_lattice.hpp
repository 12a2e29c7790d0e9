#pragma once
// The vectorizable random lattice of Moukarzel & Herrmann (docs/physics.md "Random
// lattice of Voronoi polygons"): one random point per lattice site, the Voronoi
// cells of the points as polygonal particles, the lattice (not the Delaunay
// triangulation) as the connectivity, a beam per lattice pair whose width is the
// common side of the two cells. Shared by the generators random_lattice and hpfrcc;
// the construction and its reasons are documented at the top of random_lattice.cpp.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"
#include "fracdem/schema.hpp"

namespace fracdem::random_lattice {

// A slot `width` wide and `depth` deep, cut into one edge of the outline and centred
// at `at` along that edge (x for bottom/top, y for left/right).
struct Notch {
  double at = 0, depth = 0, width = 0;
  int edge = 0;  // 0 bottom, 1 top, 2 left, 3 right
};

struct Spec {
  bool hexagonal = false;   // triangular arrangement of sites (hexagonal cells) instead of square
  std::int64_t nx = 1, ny = 1;
  double spacing = 1;       // L_c
  double disorder = 0.8;    // a / L_c in [0, 1]
  double density = 1;       // kg/m^3 (unit thickness)
  std::vector<Notch> notches;
  // Pieces that a notch cut to less than this area (in L_c²) are left out of the
  // model (generate(), not layout()): slivers beside a slot and the thin ends that
  // a slot's tip corner splits off have a tiny moment of inertia on a wide beam,
  // and their rotation would set the time step (ω Δt up to 25 at Δt = 1e-6 s in the
  // bending scene). 0 keeps every piece.
  double min_piece_area = 0.1;
  double width() const;     // square: nx L_c; hexagonal: (nx + 1/2) L_c
  double height() const;    // square: ny L_c; hexagonal: ny L_c √3/2
  // Inside the closed outline and outside the open slot of every notch.
  bool in_material(double x, double y) const;
};

// Declares lattice, nx, ny, spacing, disorder, density, notches.
void describe(Schema& s);
// Reads those keys; refuses a notch that is deeper or wider than the specimen,
// runs off its edge or meets another notch (runtime_error naming the key).
Spec spec_from(const Params& p);

struct Stats {
  std::size_t lattice_pairs = 0;              // lattice neighbour pairs whose two sites are kept
  std::size_t bonded_pairs = 0;               // of these, pairs joined by at least one bond
  std::size_t pairs_without_common_side = 0;  // Voronoi cells share no side > 1e-9 L_c (another cell cuts between)
  std::size_t split_cells = 0;                // cells a notch split into several convex pieces
  std::size_t cut_by_notches = 0;             // pairs whose common side a notch removed entirely
  std::size_t dropped_pieces = 0;             // notch-cut pieces below Spec::min_piece_area (generate())
  double dropped_area = 0;                    // their total area
};

// Edge labels of the cell polygons: a label >= 0 is the site whose bisector made
// the edge; negative labels are the outline sides and the lines of the notches.
inline constexpr std::int64_t kLeft = -1, kRight = -2, kBottom = -3, kTop = -4;
// Line t (0 the slot's tip, 1 its side at at − width/2, 2 the side at at + width/2) of notch k.
inline constexpr std::int64_t notch_label(std::size_t k, int t) {
  return -16 - 3 * static_cast<std::int64_t>(k) - t;
}

// One convex particle: a Voronoi cell clipped to the outline, or a piece of one
// that a notch split.
struct Piece {
  std::size_t site = 0;           // j nx + i of the cell's lattice site
  Vec2 origin;                    // the cell's random point (the site's point)
  std::vector<Vec2> v;            // counter-clockwise, world coordinates
  std::vector<std::int64_t> label;  // label[k]: the edge from v[k] to v[k + 1 mod n]
};

struct Bond {
  std::size_t a = 0, b = 0;  // pieces
  double width = 0;          // length of the common side
};

struct Layout {
  std::vector<Vec2> points;    // the random point of every site (also removed ones)
  std::vector<char> kept;      // 0 where a notch removed the site
  std::vector<Piece> pieces;   // in site order, the pieces of a cell in a fixed order
  std::vector<Bond> bonds;
  Stats stats;
};

// The geometry alone (what generate() stores); the same seed gives the same layout.
Layout layout(const Spec& spec, std::uint64_t seed);

// Fills m.particles (replaced: particle k is the k-th piece of layout() that is kept,
// see Spec::min_piece_area; polygons via
// set_polygon, has_rotations = true, has_polygons = true, groups), m.families
// (appends `family` if absent) and m.bonds (appended, in layout().bonds order;
// family index of `family`, width = common side), m.section_x = height,
// m.section_y = width, m.group_names = {left, right, bottom, top}.
Stats generate(const Spec& spec, std::uint64_t seed, GeneratedModel& m, const std::string& family);

}  // namespace fracdem::random_lattice
