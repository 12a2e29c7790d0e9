// Wood cells (issue 7, docs/models/wood.md; models/wood/cell_wall.hpp): the ring
// density of Wittel et al. Eq. 13 and the wall width of a hexagonal cell of that density.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "wood/cell_wall.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;
using fracdem::wood::Hexagon;
using fracdem::wood::hexagon_from_sizes;
using fracdem::wood::RingDensity;
using fracdem::wood::wall_width;
}  // namespace

TEST(WoodRing, DensityPeaksAt938NearOneThirtieth) {
  const RingDensity rho;  // a = 1.85, b = 0.2, c = −6, ρ_min = 370 kg/m³
  EXPECT_DOUBLE_EQ(rho.peak_x(), 1.0 / 30.0);
  EXPECT_NEAR(rho(1.0 / 30.0), 937.7, 0.1);  // 370 (1 + 3.7 (1/30)^0.2 e^−0.2)
  // A maximum: lower on both sides, ρ_min at the ring's start.
  EXPECT_LT(rho(1.0 / 30.0 - 1e-3), rho(1.0 / 30.0));
  EXPECT_LT(rho(1.0 / 30.0 + 1e-3), rho(1.0 / 30.0));
  EXPECT_DOUBLE_EQ(rho(0.0), 370.0);
  EXPECT_NEAR(rho(1.0), 370.0 * (1 + 3.7 * std::exp(-6.0)), 1e-9);
}

TEST(WoodCells, RegularHexagonFromItsSizes) {
  // Side 1, θ = 30°: l_T = 2 cos 30° = √3, l_R = 1 + sin 30° = 1.5; area 3√3/2.
  const Hexagon hx = hexagon_from_sizes(std::sqrt(3.0), 1.5, kPi / 6);
  EXPECT_NEAR(hx.l, 1.0, 1e-15);
  EXPECT_NEAR(hx.h, 1.0, 1e-15);
  EXPECT_NEAR(hx.area(), 1.5 * std::sqrt(3.0), 1e-15);
  // Thin walls: Gibson & Ashby's ρ*/ρ_s = (2/√3) t/l for the regular honeycomb.
  EXPECT_NEAR(hx.solid_fraction(1e-6) / 1e-6, 2.0 / std::sqrt(3.0), 1e-6);
  EXPECT_THROW(hexagon_from_sizes(2.0, 0.4, kPi / 6), std::invalid_argument);  // h = 0.4 − 1.15 sin 30° < 0
}

TEST(WoodCells, WallWidthIsTheSmallerRootOfTheSolidFraction) {
  const Hexagon hx = hexagon_from_sizes(30e-6, 25e-6, kPi / 6);  // a spruce-sized cell
  const double A = (2 - std::sin(hx.theta)) / (2 * std::cos(hx.theta)), top = (hx.h + 2 * hx.l) / (2 * A);
  for (double rho : {370.0, 600.0, 937.7}) {
    const double f = rho / 1500.0;  // ρ_c = 1500 kg/m³
    const double t = wall_width(hx, f);
    EXPECT_NEAR(hx.solid_fraction(t), f, 1e-12 * f) << rho;
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, top) << "the larger root lies beyond the top of the parabola";
    // The other root has the same solid fraction but more wall: not physical.
    const double other = 2 * top - t;
    EXPECT_NEAR(hx.solid_fraction(other), f, 1e-9 * f);
  }
}

TEST(WoodCells, UnreachableDensityIsRefusedWithTheReachableRange) {
  const Hexagon hx = hexagon_from_sizes(30e-6, 25e-6, kPi / 6);
  const double fmax = hx.max_solid_fraction();
  EXPECT_NO_THROW(wall_width(hx, 0.99 * std::min(fmax, 1.0)));
  try {
    wall_width(hx, 1.2);
    FAIL() << "a density above the cell-wall density must be refused";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("out of reach of this cell"), std::string::npos) << m;
    EXPECT_NE(m.find("reach at most"), std::string::npos) << m;
  }
  EXPECT_THROW(wall_width(hx, 0.0), std::invalid_argument);
  // The formula's parabola tops out at or above f = 1 for these cells ((h − 2l)² ≥ 0 at
  // θ = 0, and likewise for the others tried), so f < 1 is the bound a user meets.
  EXPECT_GE(fmax, 1.0);
  EXPECT_THROW(wall_width(hx, 1.0), std::invalid_argument);
}
