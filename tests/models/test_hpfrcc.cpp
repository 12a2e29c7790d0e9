// The HPFRCC model (issue 8; docs/models/hpfrcc.md; docs/physics.md "Fibre placement"):
// fibre placement statistics, the generator's families, widths and
// inclinations, the bad-input messages, and the regular lattice's modulus.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "harness.hpp"
#include "hpfrcc/fiber_placement.hpp"
#include "random_lattice/random_lattice.hpp"

using fracdem::test::build;
using fracdem::test::build_error;
using fracdem::test::num;
namespace hp = fracdem::hpfrcc;
namespace rl = fracdem::random_lattice;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLc = 1e-3;

// A 60 × 20 random lattice (a = 0.8) as the fibres' particles.
struct Specimen {
  rl::Spec spec;
  fracdem::GeneratedModel model;
  double area = 0;
  explicit Specimen(std::vector<rl::Notch> notches = {}) {
    spec.nx = 60, spec.ny = 20, spec.spacing = kLc, spec.disorder = 0.8, spec.density = 5000;
    spec.notches = std::move(notches);
    rl::generate(spec, 7, model, "matrix");
    area = spec.width() * spec.height();
    for (const auto& n : spec.notches) area -= n.width * n.depth;
  }
  hp::FiberStats place(const hp::FiberSpec& f, std::uint64_t seed, std::vector<hp::PlacedFiber>& out) const {
    const rl::Spec& s = spec;
    return hp::place_fibers(f, s.width(), s.height(), area, [&s](double x, double y) { return s.in_material(x, y); },
                            model.particles, seed, "model", out);
  }
};

// Kolmogorov–Smirnov distance of the samples from the uniform distribution on [0, 1).
double ks_uniform(std::vector<double> u) {
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  double d = 0;
  for (std::size_t k = 0; k < u.size(); ++k)
    d = std::max({d, (k + 1) / n - u[k], u[k] - k / n});
  return d;
}

std::uint32_t nearest(const fracdem::ParticleState& P, double x, double y) {
  std::uint32_t who = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < P.n; ++p) {
    const double d = std::hypot(P.x[p] - x, P.y[p] - y);
    if (d < best) best = d, who = static_cast<std::uint32_t>(p);
  }
  return who;
}

}  // namespace

// Isotropic fibres of L_f = 2 L_c: the kept fraction √(1 − (L_c/L_f)²) = 0.866 is
// far from 1, so the short-fibre rule is really exercised. 3000 thrown: the kept
// count is binomial, σ = √(N p (1 − p)) ≈ 19, and 4σ bounds it (a false alarm
// once in 16 000 seeds; the seed is fixed, so the test is deterministic).
TEST(FiberPlacement, KeptFractionAndInclinationsFollowTheIsotropicDistribution) {
  const Specimen s;
  hp::FiberSpec f;
  f.length = 2 * kLc, f.width = 4e-5, f.cell = kLc, f.volume_fraction = 0.2;
  std::vector<hp::PlacedFiber> out;
  const auto st = s.place(f, 11, out);
  ASSERT_EQ(st.thrown, static_cast<std::size_t>(std::llround(0.2 * s.area / (f.width * f.length))));
  ASSERT_GT(st.thrown, 2900u);
  const double p = hp::isotropic_kept_fraction(kLc, f.length);
  EXPECT_NEAR(p, std::sqrt(0.75), 1e-15);
  const double n = static_cast<double>(st.thrown), sigma = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(static_cast<double>(st.placed), n * p, 4 * sigma);
  EXPECT_EQ(st.placed + st.short_dropped, st.thrown);
  EXPECT_EQ(out.size(), st.placed);
  // The represented content: v_f times the kept fraction, within the same 4σ.
  EXPECT_DOUBLE_EQ(st.placed_fraction, st.placed * f.width * f.length / s.area);
  EXPECT_NEAR(st.placed_fraction, 0.2 * p, 0.2 * 4 * sigma / n);
  // Kept fibres: sin Θ uniform on [0, √(1 − c²)), φ uniform on [0, π). KS at the
  // 0.1 % level: critical distance 1.95/√n.
  std::vector<double> us, uphi;
  for (const auto& fib : out) {
    us.push_back(std::sin(fib.theta) / p);
    uphi.push_back(fib.phi / kPi);
  }
  const double crit = 1.95 / std::sqrt(static_cast<double>(out.size()));
  EXPECT_LT(ks_uniform(us), crit);
  EXPECT_LT(ks_uniform(uphi), crit);
}

// No represented fibre is shorter than a cell, in projection or as bonded, and
// each end is bonded to the particle centre nearest it; ends lie in the material.
TEST(FiberPlacement, NoFibreShorterThanACellAndEndsAtTheNearestCentres) {
  const Specimen s({rl::Notch{30e-3, 8e-3, 2e-3, 0}});
  hp::FiberSpec f;
  f.length = 8 * kLc, f.width = 1e-4, f.cell = kLc, f.volume_fraction = 0.4;
  std::vector<hp::PlacedFiber> out;
  const auto st = s.place(f, 3, out);
  ASSERT_GT(st.placed, 500u);
  const auto& P = s.model.particles;
  for (const auto& fib : out) {
    const double l2d = f.length * std::cos(fib.theta);
    EXPECT_GT(l2d, kLc);
    EXPECT_GT(fib.rest_length, kLc);
    const double hx = 0.5 * l2d * std::cos(fib.phi), hy = 0.5 * l2d * std::sin(fib.phi);
    ASSERT_TRUE(s.spec.in_material(fib.cx - hx, fib.cy - hy));
    ASSERT_TRUE(s.spec.in_material(fib.cx + hx, fib.cy + hy));
    const std::uint32_t a = nearest(P, fib.cx - hx, fib.cy - hy), b = nearest(P, fib.cx + hx, fib.cy + hy);
    EXPECT_EQ(fib.i, std::min(a, b));
    EXPECT_EQ(fib.j, std::max(a, b));
    EXPECT_NEAR(fib.rest_length, std::hypot(P.x[a] - P.x[b], P.y[a] - P.y[b]), 1e-15);
  }
}

TEST(FiberPlacement, SameSeedSameFibresPlanarAndFixedInclinations) {
  const Specimen s;
  hp::FiberSpec f;
  f.length = 8 * kLc, f.width = 1e-4, f.cell = kLc, f.volume_fraction = 0.1;
  std::vector<hp::PlacedFiber> a, b, c;
  s.place(f, 5, a);
  s.place(f, 5, b);
  s.place(f, 6, c);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].i, b[k].i);
    EXPECT_EQ(a[k].j, b[k].j);
    EXPECT_EQ(a[k].theta, b[k].theta);
  }
  std::size_t same = 0;
  for (std::size_t k = 0; k < std::min(a.size(), c.size()); ++k) same += (a[k].i == c[k].i && a[k].j == c[k].j);
  EXPECT_LT(same, a.size() / 10);
  f.inclination = hp::Inclination::Planar;
  s.place(f, 5, a);
  for (const auto& fib : a) EXPECT_EQ(fib.theta, 0.0);
  f.inclination = hp::Inclination::Fixed, f.angle = 30 * kPi / 180;
  const auto st = s.place(f, 5, a);
  EXPECT_EQ(st.short_dropped, 0u);
  for (const auto& fib : a) EXPECT_EQ(fib.theta, f.angle);
  // Θ = 85°: L_f cos Θ = 0.70 L_c, every fibre is dropped.
  f.angle = 85 * kPi / 180;
  const auto none = s.place(f, 5, a);
  EXPECT_EQ(none.placed, 0u);
  EXPECT_EQ(none.short_dropped, none.thrown);
}

namespace {

std::string hpfrcc_scene(const std::string& model_extra, double disorder = 0.8) {
  return "fracdem: 1\nseed: 4\n"
         "model: {type: hpfrcc, nx: 30, ny: 10, spacing: 1.0e-3, disorder: " + num(disorder) +
         ", density: 5000" + model_extra + "}\n"
         "bonds:\n"
         "  - {type: timoshenko_beam, family: matrix, E: 4.0e7, b_over_a: 2}\n"
         "  - {type: fiber_pullout, family: fiber, E: 2.1e8, cell_size: 1.0e-3, debond_strain: 0.02, "
         "force_ratio: 0.5, hook_slip: 0.1}\n"
         "integrator: {type: velocity_verlet, dt: 1.0e-6}\n"
         "stop: {max_steps: 1}\n";
}

}  // namespace

TEST(HpfrccGenerator, FibreBondsCarryWidthAndInclination) {
  auto b = build(hpfrcc_scene(", fiber_volume_fraction: 0.32, fiber_length: 8.0e-3, fiber_width: 1.0e-4, "
                              "fiber_inclination: fixed, fiber_angle: 40"));
  const auto& w = b.world();
  ASSERT_EQ(w.bonds.size(), 2u);
  EXPECT_EQ(w.bonds[0].family, "matrix");
  EXPECT_EQ(w.bonds[1].family, "fiber");
  const auto& fib = w.bonds[1];
  // N = round(v_f A / (h_f L_f)) = 0.32 × 300 mm² / 0.8 mm² = 120 thrown, none short at 40°.
  EXPECT_EQ(fib.size(), 120u);
  ASSERT_EQ(fib.width.size(), fib.size());
  ASSERT_EQ(fib.inclination.size(), fib.size());
  for (std::size_t k = 0; k < fib.size(); ++k) {
    EXPECT_EQ(fib.width[k], 1e-4);
    EXPECT_NEAR(fib.inclination[k], 40 * kPi / 180, 1e-15);
    EXPECT_GT(fib.rest_length[k], 1e-3);
  }
  // The matrix bonds keep the common sides as widths and get no inclination.
  EXPECT_EQ(w.bonds[0].width.size(), w.bonds[0].size());
  EXPECT_TRUE(w.bonds[0].inclination.empty());
}

// Without fibres the fibre family is empty and the scene still runs.
TEST(HpfrccGenerator, NoFibresGivesAnEmptyFibreFamily) {
  auto b = build(hpfrcc_scene(""));
  EXPECT_EQ(b.world().bonds[1].size(), 0u);
  b.sim->prepare();
  b.sim->step();
}

TEST(HpfrccGenerator, BadFibreKeysAreRefusedNamingTheKey) {
  EXPECT_NE(build_error(hpfrcc_scene(", fiber_volume_fraction: 0.2, fiber_width: 1.0e-4")).find("model.fiber_length"),
            std::string::npos);
  EXPECT_NE(build_error(hpfrcc_scene(", fiber_volume_fraction: 0.2, fiber_length: 8.0e-3")).find("model.fiber_width"),
            std::string::npos);
  EXPECT_NE(build_error(hpfrcc_scene(", fiber_volume_fraction: 0.2, fiber_length: 0.5e-3, fiber_width: 1.0e-4"))
                .find("longer than the lattice spacing"),
            std::string::npos);
  EXPECT_NE(build_error(hpfrcc_scene(", fiber_angle: 10")).find("fiber_inclination: fixed"), std::string::npos);
  const std::string same = build_error(
      hpfrcc_scene(", fiber_width: 1.0e-4, fibers: [{from: [5.4e-3, 5.5e-3], to: [5.6e-3, 5.5e-3]}]", 0.0));
  EXPECT_NE(same.find("fibers[0]"), std::string::npos) << same;
  EXPECT_NE(same.find("at least two particles"), std::string::npos) << same;
  const std::string outside = build_error(
      hpfrcc_scene(", fiber_width: 1.0e-4, fibers: [{from: [5.5e-3, 5.5e-3], to: [40e-3, 5.5e-3]}]", 0.0));
  EXPECT_NE(outside.find("must lie in the specimen"), std::string::npos) << outside;
}

// docs/physics.md "Random lattice of Voronoi polygons": with the common side as
// beam width, the regular square lattice (a = 0) has the macroscopic modulus E_b
// along an axis: each row of beams is a chain of bars of section L_c, spacing L_c,
// and the vertical beams do not deform under a homogeneous stretch along x. A
// stretch of every particle gives the kernel's work-conjugate stress over the
// specimen's area: the 29 beams of a row of 30 cells span 29 L_c of the 30 L_c
// width (the outer half cells carry no beam), so the stress is E_b · 29/30 exactly
// (up to rounding, 1e-9), E_b in the bulk.
TEST(HpfrccGenerator, RegularSquareLatticeHasTheBeamModulus) {
  const std::string text =
      hpfrcc_scene("", 0.0) + "loading: [{type: stretch, group: {all: true}, axis: x, strain_rate: 1.0}]\n";
  auto b = build(text);
  b.sim->prepare();
  b.sim->step();
  const auto obs = b.sim->observe();
  const double eps = obs.get("strain");
  ASSERT_GT(eps, 0.0);
  const double expected = 4.0e7 * 29.0 / 30.0;
  EXPECT_NEAR(obs.get("stress") / eps, expected, 1e-9 * expected);
}

// The notch's slivers (pieces a slot cuts to less than min_piece_area = 0.1 L_c²)
// are left out: with them, the rotation of a sliver on a wide beam sets the time
// step, and 3 of the first 12 seeds of the bending scene are unstable at
// Wittel et al.'s Δt = 1e-6 s (ω Δt = 2.8, 9.8, 25 for seeds 6, 11, 12). Without them every
// seed stays below ω Δt = 0.6 (measured 0.28–0.58 over seeds 1–30); the bound 1
// leaves room for the estimate's 40 power iterations.
TEST(HpfrccGenerator, NotchSliversAreLeftOutSoTheBendingTimeStepHolds) {
  const std::string scene = fracdem::test::source_file("scenes/hpfrcc_bending.yaml");
  auto wdt = [&](std::uint64_t seed, const std::string& min_area) {
    fracdem::SceneOptions o;
    o.seed = seed;
    o.set = {"model.min_piece_area=" + min_area};
    auto b = build(scene, o);
    b.sim->prepare();
    return b.sim->highest_mode().omega_max * b.world().dt;
  };
  for (std::uint64_t seed = 1; seed <= 12; ++seed) EXPECT_LT(wdt(seed, "0.1"), 1.0) << "seed " << seed;
  double worst = 0;
  for (std::uint64_t seed : {6, 11, 12}) worst = std::max(worst, wdt(seed, "0"));
  EXPECT_GT(worst, 2.0) << "with every piece kept some seed must need a smaller step";
}
