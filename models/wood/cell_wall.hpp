#pragma once
// Spruce in the RT plane (docs/models/wood.md, Wittel et al. "Anisotropic Degradation of
// Wood", Eqs. 13–14): the relative density across a year ring and the cell-wall
// width that gives a hexagonal cell that density.
//
// Density (Wittel et al. Eq. 13): ρ*(x) = ρ_min (1 + 2 a x^b e^(c x)), x ∈ [0, 1] the
// normalised radial position in the ring; a = 1.85, b = 0.2, c = −6,
// ρ_min = 370 kg/m³ by default. d/dx (x^b e^(cx)) = 0 at x = −b/c, so the peak
// lies at x = 1/30 with ρ* = 937.7 kg/m³ for these constants.
//
// Cell (Gibson & Ashby's hexagon): vertical walls of length h, inclined walls l at
// the angle θ, wall width t. Its solid-area fraction (docs/models/wood.md "The
// model"; Wittel et al.'s Eq. 14 prints it unreadably) is
//   f(t) = [(h + 2l) t − t² (2 − sin θ)/(2 cos θ)] / [2 l cos θ (h + l sin θ)],
// a downward parabola in t. f = ρ*/ρ_c (ρ_c the cell-wall density) gives
//   A t² − B t + C = 0,  A = (2 − sin θ)/(2 cos θ), B = h + 2l, C = f · 2 l cos θ (h + l sin θ),
// and the physical root is the smaller one, t = (B − √(B² − 4AC)) / (2A) = 2C / (B + √(B² − 4AC))
// (the second form has no cancellation at small f): the larger root lies beyond
// the parabola's top, where adding wall would lower the solid fraction. A density
// with B² < 4AC, or f ≥ 1, no hexagon of this shape reaches.
//
// Cell shape from the ring's sizes: tangential width l_T = 2 l cos θ (constant across
// the ring) and radial repeat l_R = h + l sin θ (a table along the ring), for a
// chosen θ: l = l_T / (2 cos θ), h = l_R − l sin θ (must be > 0).

#include <cmath>
#include <stdexcept>
#include <string>

namespace fracdem::wood {

struct RingDensity {
  double rho_min = 370.0, a = 1.85, b = 0.2, c = -6.0;  // Wittel et al. Eq. 13
  double operator()(double x) const { return rho_min * (1.0 + 2.0 * a * std::pow(x, b) * std::exp(c * x)); }
  // Where the density peaks (x = −b/c for c < 0) and its value there.
  double peak_x() const { return -b / c; }
};

struct Hexagon {
  double h, l, theta;  // vertical wall, inclined wall, angle (rad)
  double area() const { return 2.0 * l * std::cos(theta) * (h + l * std::sin(theta)); }
  // Solid-area fraction with walls of width t (docs/models/wood.md).
  double solid_fraction(double t) const {
    const double s = std::sin(theta), c = std::cos(theta);
    return ((h + 2.0 * l) * t - t * t * (2.0 - s) / (2.0 * c)) / area();
  }
  // The largest solid fraction the parabola reaches (at t = B / (2A)).
  double max_solid_fraction() const {
    const double A = (2.0 - std::sin(theta)) / (2.0 * std::cos(theta)), B = h + 2.0 * l;
    return B * B / (4.0 * A) / area();
  }
};

// Hexagon with tangential width l_T and radial repeat l_R at the angle θ (rad).
inline Hexagon hexagon_from_sizes(double l_T, double l_R, double theta) {
  if (!(l_T > 0) || !(l_R > 0)) throw std::invalid_argument("cell sizes l_T and l_R must be positive");
  if (!(std::fabs(theta) < 1.5707963267948966)) throw std::invalid_argument("cell angle must lie in (-90°, 90°)");
  Hexagon hx;
  hx.theta = theta;
  hx.l = l_T / (2.0 * std::cos(theta));
  hx.h = l_R - hx.l * std::sin(theta);
  if (!(hx.h > 0))
    throw std::invalid_argument("radial size l_R = " + std::to_string(l_R) + " is too small for l_T = " +
                                std::to_string(l_T) + " at this angle: the vertical wall h = l_R − l sin θ = " +
                                std::to_string(hx.h) + " would not be positive");
  return hx;
}

// Any convex cell whose walls of width t are offset t/2 inwards from its centre
// lines: the void is the inner offset polygon, of area A − P d + d² Σ cot(α_k/2) at
// d = t/2 (α_k the interior angles, P the perimeter), so the solid fraction is
//   f(t) = [(P/2) t − K t²] / A,  K = Σ cot(α_k/2) / 4.
// The symmetric hexagon has P/2 = h + 2l and K = (2 − sin θ)/(2 cos θ),
// docs/models/wood.md.
struct CellShape {
  double area, half_perimeter, corner;  // A, P/2, K
  double solid_fraction(double t) const { return (half_perimeter * t - corner * t * t) / area; }
  double max_solid_fraction() const { return half_perimeter * half_perimeter / (4.0 * corner) / area; }
};

inline CellShape shape_of(const Hexagon& hx) {
  return {hx.area(), hx.h + 2.0 * hx.l, (2.0 - std::sin(hx.theta)) / (2.0 * std::cos(hx.theta))};
}

// A cell of a radial file (wood.cpp): tangential width l_T, its two halves along R
// c1 and c2 wide, the radial walls (the zigzag between two files) rising or falling
// by s over each half, the tangential walls h = l_T − s long. Vertices, with R along x:
//   (0, s), (c1, 0), (c1 + c2, s), (c1 + c2, l_T), (c1, l_T + s), (0, l_T).
// Interior angles 90° + θ1 (twice), 90° + θ2 (twice), 180° − θ1 − θ2 (twice), tan θ_k = s/c_k.
struct FileCell {
  double l_T, c1, c2, s;
  double h() const { return l_T - s; }
  CellShape shape() const {
    const double t1 = std::atan2(s, c1), t2 = std::atan2(s, c2);
    auto cot = [](double a) { return std::cos(a) / std::sin(a); };
    const double sum = 2.0 * cot(0.25 * kHalfTurn + 0.5 * t1) + 2.0 * cot(0.25 * kHalfTurn + 0.5 * t2) +
                       2.0 * std::tan(0.5 * (t1 + t2));
    return {(c1 + c2) * l_T, h() + std::hypot(c1, s) + std::hypot(c2, s), sum / 4.0};
  }
  static constexpr double kHalfTurn = 3.14159265358979323846;
};

// The wall width t with shape.solid_fraction(t) = f, the smaller root (the larger
// lies beyond the parabola's top, where more wall would mean less solid); throws
// with the reachable range when no wall width gives f.
inline double wall_width(const CellShape& c, double f) {
  if (!(f > 0)) throw std::invalid_argument("relative density must be positive, found " + std::to_string(f));
  const double B = c.half_perimeter, C = f * c.area;
  const double disc = B * B - 4.0 * c.corner * C;
  const double fmax = std::min(1.0, c.max_solid_fraction());
  if (disc < 0 || f >= 1.0)
    throw std::invalid_argument("relative density ρ*/ρ_c = " + std::to_string(f) +
                                " is out of reach of this cell (area " + std::to_string(c.area) +
                                ", half perimeter " + std::to_string(B) + "): its walls reach at most " +
                                std::to_string(fmax) + "; raise the cell-wall density or enlarge the cell");
  return 2.0 * C / (B + std::sqrt(disc));
}

inline double wall_width(const Hexagon& hx, double f) { return wall_width(shape_of(hx), f); }

}  // namespace fracdem::wood
