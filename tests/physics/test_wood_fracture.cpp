// Wood fracture law wood_peeling_wall (Wittel et al. "Anisotropic Degradation of Wood",
// Fig. 13; docs/models/wood.md): cell-wall fracture σ_t = N/w ≥ p2 (wall_tension) or
// σ_b = 6 max(|t_i|, |t_j|)/w² ≥ p2 (wall_bending), and peeling of a node when the
// opposing tangential pulls differ by Δ ≥ p1 A, A the mean width of its tangential walls.
// Each mechanism is loaded alone, with the stresses from beam theory (not from the
// law's own columns): a load 1e-9 past the threshold breaks, 1e-9 short does not
// (rounding in the forces is ~1e-15 relative, so the margin decides).

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "harness.hpp"

using fracdem::BreakCause;
using fracdem::test::build;
using fracdem::test::Built;
using fracdem::test::num;

using fracdem::test::build_error;

namespace {

constexpr double kUp = 1 + 1e-9, kDown = 1 - 1e-9;

// The breaks are exactly `bonds` of `table`, recorded in this order with `cause`,
// and every other bond of the scene is intact.
void expect_only(const fracdem::World& w, std::uint32_t table, const std::vector<std::uint32_t>& bonds,
                 BreakCause cause) {
  ASSERT_EQ(w.breaks.size(), bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    EXPECT_EQ(w.breaks[k].table, table);
    EXPECT_EQ(w.breaks[k].bond, bonds[k]);
    EXPECT_EQ(w.breaks[k].cause, cause);
    EXPECT_EQ(w.breaks[k].element, w.bonds[table].id[bonds[k]]);
  }
  for (std::size_t t = 0; t < w.bonds.size(); ++t)
    for (std::size_t b = 0; b < w.bonds[t].size(); ++b) {
      bool listed = false;
      for (auto x : bonds) listed |= (t == table && b == x);
      EXPECT_EQ(w.bonds[t].broken[b], listed ? static_cast<std::uint8_t>(cause) : 0) << "table " << t << " bond " << b;
    }
}

// ---- cell-wall fracture on one Timoshenko beam -------------------------------------
// Beam (0,0)–(1,0), E = 100, width w = 0.1 (the law's own, so the fracture block
// names it too), G = E/2. Axial N = E w ε: σ_t = E ε. Turning end j by φ (end i
// held) gives |t_j| = k_d φ ≥ |t_i| = k_o φ with k_d = k_b l0² (4 + Φ),
// Φ = 12 E I/(G A l0²), k_b = E I/(l0³ (1 + Φ)), I = w³/12, A = w.
constexpr double kE = 100.0, kW = 0.1;
const double kI = kW * kW * kW / 12, kPhi = 12 * kE * kI / (0.5 * kE * kW), kKd = kE * kI / (1 + kPhi) * (4 + kPhi);
double sigma_b(double phi) { return 6 * kKd * std::fabs(phi) / (kW * kW); }
double phi_for(double sigma) { return sigma * kW * kW / (6 * kKd); }

std::string beam_scene(const std::string& law) {
  return "fracdem: 1\n"
         "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: timoshenko_beam, E: 100.0, width: 0.1}]\n"
         "fracture: [{type: wood_peeling_wall, " + law + "}]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n";
}

struct Checked {
  Built b;
  std::size_t broke;
};

// The beam with p2 = 1 Pa at strain eps and end rotations (phi_i, phi_j), checked once.
Checked beam(double eps, double phi_i, double phi_j, const std::string& law = "p2: 1.0, width: 0.1") {
  Checked c{build(beam_scene(law)), 0};
  auto& P = c.b.world().particles;
  P.x[1] = P.x0[1] + eps;
  P.theta[0] = phi_i;
  P.theta[1] = phi_j;
  c.b.sim->compute_forces();
  const auto& t = c.b.world().bonds[0];
  EXPECT_NEAR(t.axial_force[0] / kW, kE * eps, 1e-12);
  EXPECT_NEAR(6 * std::fmax(std::fabs(t.ti[0]), std::fabs(t.tj[0])) / (kW * kW),
              sigma_b(std::fabs(phi_i) > std::fabs(phi_j) ? phi_i : phi_j), 1e-12);
  c.broke = c.b.sim->check_fracture();
  return c;
}

}  // namespace

TEST(WoodWall, TensionJustPastP2BreaksJustShortDoesNot) {
  // σ_t = E ε = p2 = 1 at ε = 0.01.
  auto c = beam(0.01 * kUp, 0, 0);
  EXPECT_EQ(c.broke, 1u);
  expect_only(c.b.world(), 0, {0}, BreakCause::WallTension);
  auto d = beam(0.01 * kDown, 0, 0);
  EXPECT_EQ(d.broke, 0u);
  expect_only(d.b.world(), 0, {}, BreakCause::WallTension);
}

TEST(WoodWall, BendingJustPastP2BreaksAtEitherEndJustShortDoesNot) {
  // Small tension (σ_t = 0.1 p2) with σ_b just past p2: bending alone breaks it.
  const double phi = phi_for(1.0);
  auto c = beam(0.001, 0, phi * kUp);
  EXPECT_EQ(c.broke, 1u);
  expect_only(c.b.world(), 0, {0}, BreakCause::WallBending);
  auto e = beam(0, -phi * kUp, 0);  // the other end, the other sense: max(|t_i|, |t_j|)
  EXPECT_EQ(e.broke, 1u);
  expect_only(e.b.world(), 0, {0}, BreakCause::WallBending);
  EXPECT_EQ(beam(0.001, 0, phi * kDown).broke, 0u);
  EXPECT_EQ(beam(0, -phi * kDown, 0).broke, 0u);
}

TEST(WoodWall, BothOverP2TakeTheCauseOfTheLargerStress) {
  auto t = beam(0.02, 0, phi_for(1.5));  // σ_t = 2 p2 > σ_b = 1.5 p2
  EXPECT_EQ(t.broke, 1u);
  expect_only(t.b.world(), 0, {0}, BreakCause::WallTension);
  auto b = beam(0.012, 0, phi_for(3.0));  // σ_t = 1.2 p2 < σ_b = 3 p2
  EXPECT_EQ(b.broke, 1u);
  expect_only(b.b.world(), 0, {0}, BreakCause::WallBending);
}

TEST(WoodWall, CompressionNeverBreaksAndAddsNothingToBending) {
  EXPECT_EQ(beam(-0.5, 0, 0).broke, 0u);  // σ_t = −50 p2
  EXPECT_EQ(beam(-0.5, 0, phi_for(1.0) * kDown).broke, 0u);
  auto c = beam(-0.5, 0, phi_for(1.0) * kUp);
  EXPECT_EQ(c.broke, 1u);
  expect_only(c.b.world(), 0, {0}, BreakCause::WallBending);
}

TEST(WoodWall, ABrokenWallIsRecordedOnce) {
  auto c = beam(0.03, 0, 0);
  ASSERT_EQ(c.broke, 1u);
  c.b.sim->compute_forces();
  EXPECT_EQ(c.b.world().bonds[0].axial_force[0], 0.0);
  EXPECT_EQ(c.b.sim->check_fracture(), 0u);
  EXPECT_EQ(c.b.world().breaks.size(), 1u);
}

// ---- peeling at a honeycomb node ----------------------------------------------------
// One regular cell (l = 1, θ = 30°, central springs k = 10): node 1 at (c, 0), c = cos 30°,
// is the bottom of the V between its inclined walls to node 0 at (0, 1/2) and node 2 at
// (2c, 1/2), T̂ = ±x; no vertical wall ends there. The inclined walls are bond 0 (0–1)
// and bond 1 (1–2) of table 1. A = width = 0.1.
namespace {

const double kC = std::cos(3.14159265358979323846 / 6);

std::string cell_scene(const std::string& law) {
  return "fracdem: 1\n"
         "model: {type: honeycomb_lattice, nx: 1, ny: 1, wall_length: 1.0, density: 1.0, wall_width: 0.1}\n"
         "bonds: [{type: central_spring, family: vertical, k: 10.0}, {type: central_spring, family: inclined, k: 10.0}]\n"
         "fracture: [{type: wood_peeling_wall, " + law + "}]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n";
}

// Node 1 moved by (dx, dy); checked once with p1.
Checked cell(double p1, double dx, double dy) {
  Checked c{build(cell_scene("p1: " + num(p1) + ", peel_family: inclined, width: 0.1")), 0};
  auto& P = c.b.world().particles;
  EXPECT_NEAR(P.x0[1], kC, 1e-15);
  EXPECT_NEAR(P.y0[1], 0.0, 1e-15);
  P.x[1] += dx;
  P.y[1] += dy;
  c.b.sim->compute_forces();
  c.broke = c.b.sim->check_fracture();
  return c;
}

// Tangential component on node 1 of the spring from node 1 to a far end at (fx, fy).
double pull_x(double fx, double fy, double dx, double dy) {
  const double ux = fx - (kC + dx), uy = fy - dy;
  const double l = std::hypot(ux, uy);
  return 10.0 * (l - 1.0) * ux / l;
}

}  // namespace

TEST(WoodPeeling, NodePulledApartJustPastP1ABreaksBothTangentialWallsOnly) {
  // Node 1 pulled down by 0.1: both walls stretch and pull it up-left and up-right.
  const double right = pull_x(2 * kC, 0.5, 0, -0.1), left = pull_x(0, 0.5, 0, -0.1);
  ASSERT_GT(right, 0);
  ASSERT_LT(left, 0);
  const double delta = right - left;  // both pulling: the sum of the magnitudes
  auto c = cell(delta / 0.1 * kDown, 0, -0.1);
  EXPECT_EQ(c.broke, 2u);
  expect_only(c.b.world(), 1, {0, 1}, BreakCause::Peeling);
  auto d = cell(delta / 0.1 * kUp, 0, -0.1);
  EXPECT_EQ(d.broke, 0u);
  expect_only(d.b.world(), 1, {}, BreakCause::Peeling);
}

TEST(WoodPeeling, NodePushedAndPulledTheSameWayOrSqueezedDoesNotPeel) {
  // Node 1 moved along +x by 0.01: the right wall pushes it back, the left wall pulls
  // it back, both towards −x. Each alone is twice the threshold, but they do not pull
  // the node apart: Δ is the second-order remainder, under 1 % of either force.
  const double right = pull_x(2 * kC, 0.5, 0.01, 0), left = pull_x(0, 0.5, 0.01, 0);
  ASSERT_LT(right, 0);
  ASSERT_LT(left, 0);
  const double threshold = 0.5 * std::fmin(std::fabs(right), std::fabs(left));
  EXPECT_LT(std::fabs(right - left), 0.02 * threshold);
  // Node 1 does not peel (that would break both its walls). The corner node 0 does:
  // the stretched left wall pulls it along the wall's direction while its vertical
  // wall, on the other side of T̂, is unloaded, so Δ is the whole pull and that one
  // wall peels off.
  EXPECT_EQ(cell(threshold / 0.1, 0.01, 0).broke, 1u);
  // The same threshold peels the node when it is pulled apart (the set-up can fail).
  EXPECT_EQ(cell(threshold / 0.1, 0, -0.1).broke, 2u);
  // Squeezed from both sides (node pushed up into the V): Δ < 0, never peels.
  EXPECT_EQ(cell(1e-9, 0, 0.1).broke, 0u);
}

TEST(WoodPeeling, WithMoreThanTwoWallsTheMostOppositePairGivesTheDirection) {
  // Square lattice 3 × 2, every axis bond a "tangential" wall: node 1 at (1, 0) has
  // bonds 0 (left), 2 (right) and 3 (up); left–right are exactly opposite, so T̂ = ±x.
  // Far ends pulled apart along x by 0.01: Δ = 2 k 0.01. The corners (two walls at
  // 90°) see only ≈ k 0.01/√2 and stay. Peeling takes all three walls of node 1.
  auto run = [](double p1) {
    Checked c{build("fracdem: 1\n"
                    "model: {type: square_lattice, nx: 3, ny: 2, spacing: 1.0, density: 1.0}\n"
                    "bonds: [{type: central_spring, family: axis, k: 1.0}]\n"
                    "fracture: [{type: wood_peeling_wall, p1: " + num(p1) + ", peel_family: axis, width: 0.1}]\n"
                    "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n"),
              0};
    auto& P = c.b.world().particles;
    P.x[0] -= 0.01;
    P.x[2] += 0.01;
    c.b.sim->compute_forces();
    c.broke = c.b.sim->check_fracture();
    return c;
  };
  const double delta = 2 * 0.01;
  auto c = run(delta / 0.1 * kDown);
  EXPECT_EQ(c.broke, 3u);
  expect_only(c.b.world(), 0, {0, 2, 3}, BreakCause::Peeling);
  EXPECT_EQ(run(delta / 0.1 * kUp).broke, 0u);
}

// ---- per-bond widths from the model ---------------------------------------------------
// width_chain (tests/input/fixtures): 3 particles along x, bond 0 (0–1) of width 0.1,
// bond 1 (1–2) of width 0.2, family "walls"; central springs k = 1. The model's widths
// win over the block's width (1.0 here, which would change every threshold).
namespace {

std::string chain_scene(const std::string& law) {
  return "fracdem: 1\n"
         "plugin_path: " FRACDEM_BINARY_DIR "/tests/input/fixture_plugins/c\n"
         "model: {type: width_chain, n: 3, width: 0.1}\n"
         "bonds: [{type: central_spring, family: walls, k: 1.0}]\n"
         "fracture: [{type: wood_peeling_wall, " + law + ", width: 1.0}]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n";
}

}  // namespace

TEST(WoodWidths, WallStressUsesEachBondsOwnWidth) {
  // Both springs stretched by 0.01: N = 0.01 in each, σ_t = 0.1 in bond 0, 0.05 in bond 1.
  auto run = [](double p2) {
    Checked c{build(chain_scene("p2: " + num(p2))), 0};
    auto& P = c.b.world().particles;
    EXPECT_EQ(c.b.world().bonds[0].width.size(), 2u);
    P.x[1] += 0.01;
    P.x[2] += 0.02;
    c.b.sim->compute_forces();
    c.broke = c.b.sim->check_fracture();
    return c;
  };
  auto narrow = run(0.075);  // between the two: only the narrow wall breaks
  expect_only(narrow.b.world(), 0, {0}, BreakCause::WallTension);
  auto both = run(0.05 * kDown);
  EXPECT_EQ(both.broke, 2u);
  expect_only(both.b.world(), 0, {0, 1}, BreakCause::WallTension);
  auto one = run(0.05 * kUp);
  expect_only(one.b.world(), 0, {0}, BreakCause::WallTension);
  EXPECT_EQ(run(0.1 * kUp).broke, 0u);
  EXPECT_EQ(run(0.1 * kDown).broke, 1u);
}

TEST(WoodWidths, PeelingAreaIsTheMeanWidthOfTheNodesWalls) {
  // Ends pulled apart by 0.01: Δ = 2 × 0.01 at node 1, A = (0.1 + 0.2)/2 = 0.15.
  auto run = [](double p1) {
    Checked c{build(chain_scene("p1: " + num(p1) + ", peel_family: walls")), 0};
    auto& P = c.b.world().particles;
    P.x[0] -= 0.01;
    P.x[2] += 0.01;
    c.b.sim->compute_forces();
    c.broke = c.b.sim->check_fracture();
    return c;
  };
  auto c = run(0.02 / 0.15 * kDown);
  EXPECT_EQ(c.broke, 2u);
  expect_only(c.b.world(), 0, {0, 1}, BreakCause::Peeling);
  EXPECT_EQ(run(0.02 / 0.15 * kUp).broke, 0u);
}

// ---- Weibull thresholds -------------------------------------------------------------------
namespace {

// A chain of n nodes (spacing 1, central springs k = 1, width 1) stretched uniformly
// by eps: N = eps in every wall (σ_t = eps) and Δ = 2 eps at every inner node (A = 1).
std::vector<std::pair<std::uint64_t, BreakCause>> chain_breaks(int n, int seed, const std::string& law, double eps,
                                                               int threads = 1) {
  omp_set_num_threads(threads);
  auto b = build("fracdem: 1\nseed: " + std::to_string(seed) +
                 "\nmodel: {type: square_lattice, nx: " + std::to_string(n) + ", ny: 1, spacing: 1.0, density: 1.0}\n"
                 "bonds: [{type: central_spring, family: axis, k: 1.0}]\n"
                 "fracture: [{type: wood_peeling_wall, " + law + ", peel_family: axis, width: 1.0}]\n"
                 "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] = P.x0[p] * (1 + eps);
  b.sim->compute_forces();
  const std::size_t broke = b.sim->check_fracture();
  omp_set_num_threads(1);
  std::vector<std::pair<std::uint64_t, BreakCause>> out;
  for (const auto& e : b.world().breaks) out.emplace_back(e.element, e.cause);
  EXPECT_EQ(broke, out.size());
  return out;
}

}  // namespace

TEST(WoodWeibull, WallThresholdsFollowTheCdfAndTheSeed) {
  // P(p2 ≤ σ) = 1 − exp(−(σ/τ)^m) = 1/2 at σ = τ (ln 2)^(1/m): half of 400 walls,
  // binomial standard deviation 10; tolerance 5 of them.
  const double tau = 0.01, m = 6, eps = tau * std::pow(std::log(2.0), 1 / m);
  const std::string law = "p2: {weibull: {scale: 0.01, shape: 6}}";
  const auto a = chain_breaks(401, 7, law, eps);
  EXPECT_NEAR(static_cast<double>(a.size()), 200.0, 50.0);
  for (const auto& e : a) EXPECT_EQ(e.second, BreakCause::WallTension);
  EXPECT_EQ(chain_breaks(401, 7, law, eps), a);
  EXPECT_NE(chain_breaks(401, 8, law, eps), a);
}

TEST(WoodWeibull, PeelingThresholdsFollowTheCdfAndTheSeed) {
  // A node peels with probability F = 1 − exp(−(2 eps/τ)^m) = 0.3, independently; an
  // inner wall (both ends inner nodes, 398 of them) breaks if either end peels:
  // 1 − (1 − F)² = 0.51. Standard deviation of the count ≲ 15 (neighbouring walls
  // share a node); tolerance 75.
  const double tau = 0.02, m = 4, eps = 0.5 * tau * std::pow(-std::log(0.7), 1 / m);
  const std::string law = "p1: {weibull: {scale: 0.02, shape: 4}}";
  const auto a = chain_breaks(401, 7, law, eps);
  std::size_t inner = 0;
  for (const auto& e : a) {
    EXPECT_EQ(e.second, BreakCause::Peeling);
    inner += (e.first != 0 && e.first != 399);  // the end walls: bonds 0 and 399
  }
  EXPECT_NEAR(static_cast<double>(inner), 0.51 * 398, 75.0);
  EXPECT_EQ(chain_breaks(401, 7, law, eps), a);
  EXPECT_NE(chain_breaks(401, 8, law, eps), a);
}

TEST(WoodWeibull, BothMechanismsGiveTheSameBreaksOnOneAndFourThreads) {
  // 10 000 walls and 9 999 peeling nodes: both loops run on the thread team.
  const std::string law = "p1: {weibull: {scale: 0.02, shape: 6}}, p2: {weibull: {scale: 0.01, shape: 6}}";
  const auto a = chain_breaks(10001, 7, law, 0.0095, 1);
  const auto b = chain_breaks(10001, 7, law, 0.0095, 4);
  std::size_t walls = 0, peels = 0;
  for (const auto& e : a) (e.second == BreakCause::WallTension ? walls : peels) += 1;
  EXPECT_GT(walls, 1000u);
  EXPECT_GT(peels, 100u);
  EXPECT_EQ(a, b);
}

// ---- breaks.csv -------------------------------------------------------------------------------
TEST(WoodOutput, BreaksCsvNamesTheCause) {
  namespace fs = std::filesystem;
  auto causes = [](Built& b, const std::string& name) {
    const std::string dir = (fs::temp_directory_path() / ("fracdem_wood_" + name)).string();
    fracdem::test::run_quiet(b, dir);
    std::ifstream f(dir + "/breaks.csv");
    std::string line, out;
    std::getline(f, line);
    while (std::getline(f, line)) out += line.substr(line.rfind(',') + 1) + ";";
    fs::remove_all(dir);
    return out;
  };
  const std::string csv = "output: [{type: csv, every: 1}]\n";
  auto t = build(beam_scene("p2: 1.0, width: 0.1") + csv);
  t.world().particles.x[1] += 0.02;  // σ_t = 2 p2
  EXPECT_EQ(causes(t, "tension"), "wall_tension;");
  auto b = build(beam_scene("p2: 1.0, width: 0.1") + csv);
  b.world().particles.theta[1] = phi_for(2.0);
  EXPECT_EQ(causes(b, "bending"), "wall_bending;");
  auto p = build(cell_scene("p1: 1.0, peel_family: inclined, width: 0.1") + csv);
  p.world().particles.y[1] -= 0.1;  // Δ ≈ 1.4 ≫ p1 A = 0.1
  EXPECT_EQ(causes(p, "peeling"), "peeling;peeling;");
}

// ---- bad input ------------------------------------------------------------------------------------
TEST(WoodInput, BadBlocksAreRefusedWithTheFix) {
  std::string e = build_error(beam_scene("width: 0.1"));
  EXPECT_NE(e.find("fracture[0]: give p1 (peeling strength, Pa), p2 (cell-wall strength, Pa) or both"),
            std::string::npos)
      << e;
  e = build_error(beam_scene("p2: 1.0"));
  EXPECT_NE(e.find("fracture[0].width: the model gives the bonds of bonds[0] (no family: every family of the model) "
                   "no width"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("give width (m) in this block"), std::string::npos) << e;
  e = build_error(cell_scene("p1: 1.0, width: 0.1"));  // peel_family defaults to tangential
  EXPECT_NE(e.find("fracture[0].peel_family: no bond block takes family 'tangential'; the bond tables' families are: "
                   "vertical, inclined"),
            std::string::npos)
      << e;
  e = build_error(cell_scene("p1: 1.0, peel_family: inclined"));
  EXPECT_NE(e.find("fracture[0].width: the model gives the bonds of bonds[1] (family 'inclined') no width"),
            std::string::npos)
      << e;
  e = build_error(cell_scene("p2: 1.0, wall_family: radial, width: 0.1"));
  EXPECT_NE(e.find("fracture[0].wall_family: no bond block takes family 'radial'; the bond tables' families are: "
                   "vertical, inclined"),
            std::string::npos)
      << e;
  // A negative strength is refused by the schema.
  e = build_error(beam_scene("p2: -1.0, width: 0.1"));
  EXPECT_NE(e.find("fracture[0].p2"), std::string::npos) << e;
}

TEST(WoodWall, WallFamilyLimitsTheCheckToItsTable) {
  // Node 3 of the cell lifted by 0.1: the vertical wall 0–3 (table 0, bond 0) carries
  // N = k 0.1 = 1, σ_t = 10 > p2 = 5; the inclined wall 3–4 shortens. Only a check
  // that includes the vertical table breaks it.
  auto run = [](const std::string& family) {
    Checked c{build(cell_scene("p2: 5.0, width: 0.1" + family)), 0};
    c.b.world().particles.y[3] += 0.1;
    c.b.sim->compute_forces();
    c.broke = c.b.sim->check_fracture();
    return c;
  };
  auto all = run("");
  expect_only(all.b.world(), 0, {0}, BreakCause::WallTension);
  auto vertical = run(", wall_family: vertical");
  expect_only(vertical.b.world(), 0, {0}, BreakCause::WallTension);
  EXPECT_EQ(run(", wall_family: inclined").broke, 0u);
}
