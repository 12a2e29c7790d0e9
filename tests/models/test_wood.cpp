// Spruce wood in the RT plane (issue 7, docs/models/wood.md; models/wood): the cells of
// the ring reproduce the density profile of Wittel et al. Eq. 13 (each cell's solid fraction
// measured by clipping its void out of its outline, independently of the
// solid-fraction formula the generator solves), the generated walls and masses
// follow the cells, unreachable densities are refused, and the constitutive scene
// gives the paper's E_T/E_R = 0.65 within 10 %.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "harness.hpp"
#include "wood/cell_wall.hpp"
#include "wood/ring_layout.hpp"

using fracdem::test::build;
using fracdem::test::read_csv;
using fracdem::test::source_file;
using fracdem::test::Table;
namespace fs = std::filesystem;
namespace wood = fracdem::wood;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kScene = "scenes/wood_constitutive.yaml";

// The default ring of the constitutive scene.
wood::SizeTable default_table() {
  wood::SizeTable t;
  t.x = {0.0, 0.03, 0.15, 0.3, 0.5, 1.0};
  t.size = {20e-6, 12e-6, 15e-6, 28e-6, 35e-6, 38e-6};
  return t;
}

struct Pt {
  double x, y;
};
double area(const std::vector<Pt>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Pt &u = p[k], &v = p[(k + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * a;
}
// Keeps the part of the polygon on the left of the directed line a→b moved left by d.
std::vector<Pt> clip(const std::vector<Pt>& poly, Pt a, Pt b, double d) {
  const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
  const double nx = -ey / len, ny = ex / len;  // left normal (counter-clockwise polygon: inwards)
  auto side = [&](Pt p) { return (p.x - a.x) * nx + (p.y - a.y) * ny - d; };
  std::vector<Pt> out;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Pt p = poly[k], q = poly[(k + 1) % poly.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const double f = sp / (sp - sq);
      out.push_back({p.x + f * (q.x - p.x), p.y + f * (q.y - p.y)});
    }
  }
  return out;
}
// Solid fraction of a cell with walls of width t centred on its outline: 1 − void/area,
// the void the outline with every side moved inwards by t/2.
double clipped_solid_fraction(const std::vector<Pt>& outline, double t) {
  std::vector<Pt> v = outline;
  for (std::size_t k = 0; k < outline.size(); ++k) v = clip(v, outline[k], outline[(k + 1) % outline.size()], t / 2);
  return 1.0 - area(v) / area(outline);
}
std::vector<Pt> outline(const wood::FileCell& c) {  // counter-clockwise, R along x
  return {{0, c.s}, {c.c1, 0}, {c.c1 + c.c2, c.s}, {c.c1 + c.c2, c.l_T}, {c.c1, c.l_T + c.s}, {0, c.l_T}};
}

// Half-cell boundary q of the rings repeated along R.
double X(const wood::RingLayout& r, std::size_t q) {
  return static_cast<double>(q / r.halves()) * r.width + r.boundary[q % r.halves()];
}

Table run_constitutive(const std::string& name, std::vector<std::string> set) {
  fracdem::SceneOptions o;
  o.set = std::move(set);
  auto b = build(source_file(kScene), o);
  const fs::path dir = fs::temp_directory_path() / ("fracdem_wood_" + name);
  const auto r = fracdem::test::run_quiet(b, dir.string());
  EXPECT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  return read_csv((dir / "observables.csv").string());
}

}  // namespace

TEST(WoodCells, ClippedVoidAgreesWithTheSolidFractionFormula) {
  // The symmetric hexagon (docs/models/wood.md's formula) and two uneven file cells.
  const wood::Hexagon hx = wood::hexagon_from_sizes(30e-6, 25e-6, 25 * kPi / 180);
  const double s = hx.l * std::sin(hx.theta), c = hx.l * std::cos(hx.theta);
  const std::vector<Pt> hex = {{0, s}, {c, 0}, {2 * c, s}, {2 * c, s + hx.h}, {c, 2 * s + hx.h}, {0, s + hx.h}};
  for (double t : {1e-6, 4e-6, 8e-6}) {
    EXPECT_NEAR(clipped_solid_fraction(hex, t), hx.solid_fraction(t), 1e-12) << t;
    const wood::FileCell fc{30e-6, 6e-6, 9e-6, 2.5e-6};
    EXPECT_NEAR(clipped_solid_fraction(outline(fc), t), fc.shape().solid_fraction(t), 1e-12) << t;
  }
}

TEST(WoodRing, EveryCellHasTheSolidFractionOfItsDensity) {
  // Each cell of the default ring, for several cell angles: the solid fraction of its
  // walls (by clipping) is ρ*(x)/ρ_c at its centre, within 0.5 % (issue 7); the
  // solver is exact, so 1e-9 is asserted. l_R follows the table at the centre to
  // second order in the table's slope, but a cell across the table's kink at x = 0.03
  // (its minimum) averages the two sides: within 4 % there (3.2 % measured).
  const wood::SizeTable table = default_table();
  const wood::RingDensity rho;
  const auto ring = wood::make_ring(table, 40);
  ASSERT_EQ(ring.halves(), 80u);
  EXPECT_NEAR(ring.boundary.back(), ring.width, 1e-18);
  double peak = 0;
  for (double theta : {2.0, 8.0, 20.0}) {
    const double stagger = 15e-6 * std::tan(theta * kPi / 180);
    for (std::size_t q = 0; q < ring.halves(); ++q) {  // the last cell straddles the ring's end
      const double x0 = X(ring, q), x1 = X(ring, q + 1), x2 = X(ring, q + 2);
      const wood::FileCell cell{30e-6, x1 - x0, x2 - x1, stagger};
      const double x = std::fmod(0.5 * (x0 + x2) / ring.width, 1.0), f = rho(x) / 1500.0;
      const double t = wood::wall_width(cell.shape(), f);
      ASSERT_NEAR(clipped_solid_fraction(outline(cell), t) / f - 1.0, 0.0, 1e-9) << "x = " << x << " θ = " << theta;
      // The smaller root: thinner than at the parabola's top.
      const auto sh = cell.shape();
      EXPECT_LT(t, sh.half_perimeter / (2 * sh.corner));
      // (The cell across the ring boundary spans the table's jump from 38 to 20 µm.)
      if (q + 1 < ring.halves()) {
        EXPECT_NEAR((x2 - x0) / table(x), 1.0, 0.04) << "x = " << x;
      }
      peak = std::max(peak, rho(x));
    }
  }
  // The densest cell sits next to the peak of Eq. 13 (937.7 kg/m³ at x = 1/30).
  EXPECT_GT(peak, 930.0);
  EXPECT_LE(peak, 937.8);
}

TEST(WoodRing, HalfCellsFollowTheTableAtTheirCentres) {
  const wood::SizeTable table = default_table();
  const auto ring = wood::make_ring(table, 40);
  for (std::size_t q = 0; q < ring.halves(); ++q) {
    const double a = ring.boundary[q], b = ring.boundary[q + 1];
    EXPECT_NEAR(b - a, 0.5 * table(0.5 * (a + b) / ring.width), 1e-15) << q;  // the fixed point
  }
  // A uniform table gives equal cells.
  wood::SizeTable flat;
  flat.x = {0.0};
  flat.size = {30e-6};
  const auto even = wood::make_ring(flat, 10);
  EXPECT_NEAR(even.width, 10 * 30e-6, 1e-18);
}

TEST(WoodGenerator, WallsMassesAndGroupsFollowTheCells) {
  auto b = build(source_file(kScene));
  const auto& W = b.world();
  const auto& P = W.particles;
  ASSERT_EQ(W.bonds.size(), 2u);
  const auto& radial = W.bonds[0];
  const auto& tang = W.bonds[1];
  EXPECT_EQ(radial.family, "radial");
  EXPECT_EQ(tang.family, "tangential");
  const double lt = 30e-6, s = 15e-6 * std::tan(8 * kPi / 180);
  // RT (radial_angle 0): tangential walls along y, h = l_T − s long; radial walls rise by s.
  for (std::size_t k = 0; k < tang.size(); ++k) {
    ASSERT_NEAR(P.x[tang.j[k]] - P.x[tang.i[k]], 0.0, 1e-18);
    ASSERT_NEAR(tang.rest_length[k], lt - s, 1e-15);
  }
  for (std::size_t k = 0; k < radial.size(); ++k) ASSERT_NEAR(std::fabs(P.y[radial.j[k]] - P.y[radial.i[k]]), s, 1e-15);
  // Widths: the sum of the shares t/2 of the two cells a wall bounds (on the outline the
  // cell outside keeps its share), so between the thinnest double wall of the ring and
  // the thickest.
  const auto ring = wood::make_ring(default_table(), 40);
  double tmin = 1, tmax = 0;
  for (std::size_t q = 0; q < ring.halves(); ++q) {
    const double x0 = X(ring, q), x1 = X(ring, q + 1), x2 = X(ring, q + 2);
    const double t = wood::wall_width(wood::FileCell{lt, x1 - x0, x2 - x1, s}.shape(),
                                      wood::RingDensity{}(std::fmod(0.5 * (x0 + x2) / ring.width, 1.0)) / 1500.0);
    tmin = std::min(tmin, t), tmax = std::max(tmax, t);
  }
  for (const auto* T : {&radial, &tang}) {
    ASSERT_EQ(T->width.size(), T->size());
    const auto [lo, hi] = std::minmax_element(T->width.begin(), T->width.end());
    EXPECT_GE(*lo, tmin * (1 - 1e-12));
    EXPECT_LE(*hi, tmax * (1 + 1e-12));
    EXPECT_GT(*hi, 0.9 * tmax);  // two latewood cells' shares
  }
  // Mass: the cells' ρ* A, so the specimen's mean density is the ring's (516.2 kg/m³ for
  // this table, the cell-weighted mean of Eq. 13), within the 1 % that the cells cut
  // by the edges add or take.
  const double mass = std::accumulate(P.mass.begin(), P.mass.end(), 0.0);
  EXPECT_NEAR(mass / (W.section_x * W.section_y) / 516.2, 1.0, 0.01);
  // Groups: the vertical boundaries hold nodes on both sides, none in both.
  ASSERT_EQ(W.group_names.size(), 4u);
  std::size_t left = 0, right = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    left += (P.group[p] & 1u) != 0, right += (P.group[p] & 2u) != 0;
    ASSERT_NE(P.group[p] & 3u, 3u);
  }
  EXPECT_GT(left, 30u);
  EXPECT_GT(right, 30u);
}

TEST(WoodGenerator, TurnedSpecimensKeepTheCells) {
  // TR and RT45 turn the same cells: the same wall lengths, and the turned walls point
  // along the turned directions.
  for (double angle : {90.0, 45.0}) {
    fracdem::SceneOptions o;
    o.set = {"model.radial_angle=" + std::to_string(angle)};
    auto b = build(source_file(kScene), o);
    const auto& W = b.world();
    const auto& P = W.particles;
    const auto& tang = W.bonds[1];
    const double a = angle * kPi / 180;
    for (std::size_t k = 0; k < tang.size(); ++k) {
      const double dx = P.x[tang.j[k]] - P.x[tang.i[k]], dy = P.y[tang.j[k]] - P.y[tang.i[k]];
      // T is R turned by 90°: (−sin α, cos α).
      ASSERT_NEAR(std::fabs(-std::sin(a) * dx + std::cos(a) * dy), tang.rest_length[k], 1e-15) << angle;
    }
    double mass = 0;
    for (double m : P.mass) mass += m;
    EXPECT_NEAR(mass / (W.section_x * W.section_y) / 516.2, 1.0, 0.03) << angle;  // more cut cells at 45° (2.8 %)
    for (std::size_t p = 0; p < P.n; ++p) {
      ASSERT_GE(P.x[p], -30e-6);
      ASSERT_LE(P.x[p], W.section_y + 30e-6);
    }
  }
}

TEST(WoodGenerator, UnreachableDensityAndBadTablesAreRefused) {
  // A cell-wall density below the ring's peak: no wall width gives ρ*/ρ_c ≥ 1.
  fracdem::SceneOptions o;
  o.set = {"model.wall_density=900"};
  try {
    build(source_file(kScene), o);
    FAIL() << "ρ_c below the peak density must be refused";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("model: the cell at x = "), std::string::npos) << m;
    EXPECT_NE(m.find("out of reach of this cell"), std::string::npos) << m;
  }
  o.set = {"model.radial_size=[{x: 0.5, size: 3.0e-5}, {x: 0.2, size: 2.0e-5}]"};
  try {
    build(source_file(kScene), o);
    FAIL() << "a table whose x decreases must be refused";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("model.radial_size: entry 1: x must increase"), std::string::npos) << m;
  }
}

TEST(WoodConstitutive, ModuliRatioIsThePapers) {
  // Seed: "E_T/E_R = 0.65, in good agreement with experimental values". One strain
  // step of 1e-4 (linear: the secant modulus changes by < 1e-3 up to 1e-3, measured)
  // along R (RT) and along T (TR), failure off.
  const Table r = run_constitutive("rt", {"quasi_static.max_strain=1e-4"});
  const Table t = run_constitutive("tr", {"quasi_static.max_strain=1e-4", "model.radial_angle=90"});
  const double e_r = r["stress"].back() / r["strain"].back(), e_t = t["stress"].back() / t["strain"].back();
  EXPECT_NEAR(r["strain"].back(), 1e-4, 1e-12);
  EXPECT_NEAR(e_t / e_r / 0.65, 1.0, 0.10) << "E_R " << e_r << " E_T " << e_t;
  // The walls along R stretch, those along T bend: R is the stiff direction, and both
  // moduli lie between spruce's measured values and twice them (E_R 0.7–1.0 GPa,
  // E_T 0.4–0.6 GPa at about 450 kg/m³) for a wall modulus of 10 GPa.
  EXPECT_GT(e_r, 0.7e9);
  EXPECT_LT(e_r, 2.0e9);
  EXPECT_GT(e_t, 0.4e9);
  EXPECT_LT(e_t, 1.2e9);
}
