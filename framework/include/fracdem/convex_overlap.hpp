#pragma once
// Overlap of two convex polygons, or of a convex polygon and a half-plane: the
// geometry of the polygon contact of Wittel et al. Eqs. 5–6, docs/physics.md
// "Overlapping polygons".
//
// The overlap region is found by clipping one polygon with every edge line of
// the other (Sutherland–Hodgman). The side of each vertex is decided by CGAL's
// exact orientation predicate (Exact_predicates_inexact_constructions_kernel),
// so the combinatorics stay consistent in every degenerate configuration; cut
// points are inexact constructions in double precision. Each edge of the result
// remembers which polygon's boundary it lies on; the boundary intersection points
// are the vertices where that owner changes. The contact line runs through two
// of them, P1 and P2, and its normal n is the contact normal.
//
// Regular case: the boundaries cross twice; n ⟂ P2 − P1, oriented from A to B
// (n · (x_B − x_A) > 0 for the bodies' reference points).
// Documented degenerate cases, all finite:
//   - no overlap, or only touching (vertex on edge, collinear edges, shared
//     vertex): area 0, the function returns false;
//   - the boundaries cross more than twice (deep overlap of rotated shapes): the
//     two crossing points farthest apart define the line;
//   - no crossing (one polygon inside the other, or identical polygons) or two
//     coinciding crossings: n along x_B − x_A, or (1, 0) when the reference
//     points coincide; line_length is then 0;
//   - n ⟂ x_B − x_A exactly: the sign is chosen so that n points from x_A to the
//     overlap centroid, else +.
// Written for the step loop: no allocation, buffers on the stack.

#include <cmath>
#include <cstddef>

namespace fracdem {

// Polygons with more vertices are refused by the laws that use this (at init).
inline constexpr std::size_t kMaxPolygonVertices = 64;

struct ConvexOverlap {
  double area = 0;         // area of the overlap region
  double cx = 0, cy = 0;   // its centroid: where the contact force acts
  double nx = 1, ny = 0;   // unit contact normal, from A towards B
  double line_length = 0;  // |P2 − P1|; 0 when the boundaries do not cross
  int crossings = 0;       // boundary intersection points found (2 in the regular case)
  double p1x = 0, p1y = 0, p2x = 0, p2y = 0;
};

// A and B: counter-clockwise convex polygons (world coordinates), at most
// kMaxPolygonVertices each; (xa, ya), (xb, yb): their reference points
// (centroids). Returns false, with area 0, when the interiors do not overlap.
bool convex_overlap(const double* ax, const double* ay, std::size_t na, const double* bx, const double* by,
                    std::size_t nb, double xa, double ya, double xb, double yb, ConvexOverlap& out);

// Overlap of the counter-clockwise convex polygon B with the half-plane
// {p : (p − q) · m < 0} behind the line through q with unit normal m (m points
// out of the half-plane, to where the particles are). The normal is m: from the
// half-plane (A) to B. Returns false when B does not reach behind the line.
bool halfplane_overlap(const double* bx, const double* by, std::size_t nb, double qx, double qy, double mx,
                       double my, ConvexOverlap& out);

// Sets o's normal from its contact line, as described above: ⟂ P2 − P1,
// oriented from A to B (n · (x_B − x_A) > 0; on a tie towards the centroid);
// without a line, along x_B − x_A, or (1, 0) when the reference points coincide.
// convex_overlap uses it, and so can a contact law with regions of other shapes
// (polygon_overlap's circles), so that every region gets the same normal rule.
inline void orient_contact_normal(ConvexOverlap& o, double xa, double ya, double xb, double yb) {
  double nx, ny;
  if (o.line_length > 0) {
    nx = -(o.p2y - o.p1y) / o.line_length;
    ny = (o.p2x - o.p1x) / o.line_length;
    double s = nx * (xb - xa) + ny * (yb - ya);
    if (s == 0) s = nx * (o.cx - xa) + ny * (o.cy - ya);
    if (s < 0) nx = -nx, ny = -ny;
  } else {
    const double dx = xb - xa, dy = yb - ya, d = std::hypot(dx, dy);
    if (d > 0) nx = dx / d, ny = dy / d;
    else nx = 1, ny = 0;
  }
  o.nx = nx, o.ny = ny;
}

}  // namespace fracdem
