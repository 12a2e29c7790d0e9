// Three-phase fibre pull-out fiber_pullout (Wittel et al. Fig. 17, docs/physics.md "Fibre
// pull-out").
//
// Fibres come from the fixture generator fiber_pairs (tests/input/fixtures): separate
// two-particle fibres of chord l0 = 8 with an inclination Θ to the plane. The law's
// parameters here: E_f h_f = 1000 · 0.01 = 10, so k_f = 10/8 = 1.25; debond strain
// 0.01, so w1 = 0.08 and F1 = 0.1; F2/F1 = 0.4, F2 = 0.04; d_f = 0.5 L_c with L_c = 1;
// L_e = l0/(2 cos Θ) = 4 for Θ = 0. The expected curves are written here as the
// piecewise-linear envelope through (0, 0), (w1, F1), (w1 + d_f, F2), (L_e, 0) and
// the unloading line F' = k(s) (w − s), not through the law's own slip function.
//
// Tolerances: positions are O(10), so the elongation l − l0 carries a rounding of
// about 1e-15 and the forces k_f times that, ~2e-15, i.e. ~2e-14 of F1; kEps = 1e-12 F1
// leaves a factor 50. Thresholds (rupture, cut-off) are probed 1e-9 (relative) either
// side, far beyond that rounding, so the margin decides.

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "harness.hpp"

using fracdem::BreakCause;
using fracdem::test::build;
using fracdem::test::build_error;
using fracdem::test::Built;
using fracdem::test::num;

namespace {

constexpr double kL0 = 8.0, kKf = 1.25, kW1 = 0.08, kF1 = 0.1, kR = 0.4, kF2 = 0.04, kDf = 0.5;
constexpr double kEps = 1e-12 * kF1;
constexpr double kUp = 1 + 1e-9, kDown = 1 - 1e-9;

const std::string kLaw = "E: 1000.0, width: 0.01, cell_size: 1.0, debond_strain: 0.01, force_ratio: 0.4, hook_slip: 0.5";

std::string scene(const std::string& model, const std::string& law = kLaw, const std::string& rest = "") {
  return "fracdem: 1\nseed: 11\n"
         "plugin_path: " FRACDEM_BINARY_DIR "/tests/input/fixture_plugins/c\n"
         "model: {type: fiber_pairs, length: 8.0" + model + "}\n"
         "bonds: [{type: fiber_pullout, " + law + "}]\n" +
         (rest.empty() ? "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n" : rest);
}

std::string inclined(double theta, const std::string& more = "") { return ", inclination: " + num(theta) + more; }

double embedded(double theta) { return kL0 / (2 * std::cos(theta)); }

// Envelope in fibre coordinates for embedded length le: piecewise linear.
double envelope(double w, double le) {
  if (w <= kW1) return kKf * w;
  if (w <= kW1 + kDf) return kF1 + (kF2 - kF1) * (w - kW1) / kDf;
  if (w <= le) return kF2 * (le - w) / (le - kW1 - kDf);
  return 0.0;
}

// Slip and stiffness after the largest opening wmax, from the envelope: on it,
// F_env = k(s) (w − s) with k falling linearly from k_f to r k_f over s ∈ [0, d_f].
double slip(double wmax, double le) {
  if (wmax <= kW1) return 0.0;
  if (wmax <= kW1 + kDf) return wmax - kW1;
  return wmax - envelope(wmax, le) / (kR * kKf);
}
double stiffness(double s) { return s < kDf ? kKf * (1 - (1 - kR) * s / kDf) : kR * kKf; }

// Sets fibre 0 (chord along x, end i at the origin) to the elongation delta and
// evaluates; commit: also the history update of an accepted step. Returns the
// in-plane chord force F.
double at(Built& b, double delta, bool commit = true, std::size_t fibre = 0) {
  auto& P = b.world().particles;
  const std::size_t j = 2 * fibre + 1;
  P.x[j] = P.x[j - 1] + kL0 + delta;
  b.sim->compute_forces();
  const double f = b.world().bonds[0].axial_force[fibre];
  if (commit) b.sim->commit_bond_history();
  return f;
}

std::uint8_t cause(Built& b, std::size_t bond = 0) { return b.world().bonds[0].broken[bond]; }
constexpr std::uint8_t code(BreakCause c) { return static_cast<std::uint8_t>(c); }

}  // namespace

// ---- the aligned fibre's curve --------------------------------------------------------

TEST(FiberPullout, AlignedFibreTracesTheThreePhasesAndPullsOut) {
  auto b = build(scene(""));
  ASSERT_EQ(b.world().bonds[0].size(), 1u);
  ASSERT_TRUE(b.world().bonds[0].inclination.empty());  // Θ = 0: the model gives none
  const double le = embedded(0);
  ASSERT_EQ(le, 4.0);
  // The path: fine steps with the three kinks on it exactly.
  std::vector<double> w;
  for (double v = 0; v < le; v += 0.002) w.push_back(v);
  w.push_back(kW1), w.push_back(kW1 + kDf), w.push_back(le * (1 - 1e-9));
  std::sort(w.begin(), w.end());
  double worst = 0, prev = 0;
  for (double v : w) {
    const double f = at(b, v);
    worst = std::max(worst, std::fabs(f - envelope(v, le)));
    ASSERT_EQ(cause(b), 0) << "w = " << v;
    // A continuous curve: no step in force bigger than the steepest slope k_f allows.
    EXPECT_LE(std::fabs(f - prev), kKf * 0.002 + kEps) << "w = " << v;
    prev = f;
  }
  EXPECT_LT(worst, kEps);
  // The corners themselves, relative 1e-12.
  auto c = build(scene(""));
  EXPECT_NEAR(at(c, kW1), kF1, 1e-12 * kF1);
  EXPECT_NEAR(at(c, kW1 + kDf), kF2, 1e-12 * kF2);
  // Phase C is one straight line to zero at L_e: the force at the midpoint is the
  // mean of its end values, and just short of L_e it is F2 times the remaining fraction.
  const double wm = 0.5 * (kW1 + kDf + le);
  EXPECT_NEAR(at(c, wm), 0.5 * kF2, kEps);
  EXPECT_NEAR(at(c, le * (1 - 1e-6)), kF2 * le * 1e-6 / (le - kW1 - kDf), kEps);
  EXPECT_EQ(cause(c), 0);
  // Full pull-out: at w = L_e the fibre ends, cause pullout.
  EXPECT_NEAR(at(b, le), 0.0, kEps);
  EXPECT_EQ(cause(b), code(BreakCause::PullOut));
  ASSERT_EQ(b.world().breaks.size(), 1u);
  EXPECT_EQ(b.world().breaks[0].cause, BreakCause::PullOut);
  EXPECT_EQ(b.world().break_causes.name(b.world().breaks[0].cause), "pullout");
  // A pulled-out fibre carries nothing, in tension or compression, and is not ended twice.
  EXPECT_EQ(at(b, 0.5 * le), 0.0);
  EXPECT_EQ(at(b, -0.3), 0.0);
  EXPECT_EQ(b.world().particles.fx[0], 0.0);
  EXPECT_EQ(b.world().breaks.size(), 1u);
  EXPECT_EQ(b.sim->potential_energy(), 0.0);
}

// ---- inclined fibres ---------------------------------------------------------------------

TEST(FiberPullout, EveryFibreGetsItsInclinationTheFirstIncluded) {
  const double th = 30 * M_PI / 180;
  auto a = build(scene(inclined(th, ", n: 3")));
  EXPECT_EQ(a.world().bonds[0].inclination, (std::vector<double>{th, th, th}));
  auto b = build(scene(inclined(th, ", n: 3, first_aligned: true")));
  EXPECT_EQ(b.world().bonds[0].inclination, (std::vector<double>{0.0, th, th}));
  // Each fibre acts with its own: at the same elongation the chord forces are cos²Θ apart (phase A).
  auto& P = b.world().particles;
  for (std::size_t k = 0; k < 3; ++k) P.x[2 * k + 1] += 0.05;
  b.sim->compute_forces();
  const auto& f = b.world().bonds[0].axial_force;
  EXPECT_NEAR(f[0], kKf * 0.05, kEps);
  EXPECT_NEAR(f[1], kKf * 0.05 * std::cos(th) * std::cos(th), kEps);
  EXPECT_EQ(f[1], f[2]);
}

TEST(FiberPullout, InclinedFibreIsTheAlignedCurveScaledByCosTheta) {
  for (double deg : {30.0, 60.0}) {
    const double th = deg * M_PI / 180, c = std::cos(th), le = embedded(th);
    auto ref = build(scene(""));  // Θ = 0, same l0 and k_f: its curve in A and B is F'_0(w)
    auto b = build(scene(inclined(th)));
    ASSERT_EQ(b.world().bonds[0].inclination.size(), 1u);
    double worst = 0;
    // A and B do not depend on L_e: compare with the aligned fibre at the same opening w = Δ cos Θ.
    for (double w = 0; w <= kW1 + kDf + 1e-12; w += 0.005) {
      const double f0 = at(ref, w);
      const double f = at(b, w / c);
      worst = std::max(worst, std::fabs(f / c - f0));
    }
    EXPECT_LT(worst, kEps) << deg << " degrees";
    // C depends on L_e = l0/(2 cos Θ): against the envelope with that length, to pull-out at w = L_e.
    worst = 0;
    for (double w = kW1 + kDf; w < le * (1 - 1e-6); w += 0.01) {
      worst = std::max(worst, std::fabs(at(b, w / c) / c - envelope(w, le)));
      ASSERT_EQ(cause(b), 0) << deg << " degrees, w = " << w;
    }
    EXPECT_LT(worst, kEps) << deg << " degrees";
    at(b, le / c * (1 + 1e-12));
    EXPECT_EQ(cause(b), code(BreakCause::PullOut)) << deg << " degrees";
  }
}

TEST(FiberPullout, WorkAlongTheChordIsTheFibreWorkAndUnloadingGivesBackTheElasticEnergy) {
  const double th = 30 * M_PI / 180, c = std::cos(th), le = embedded(th);
  auto b = build(scene(inclined(th)));
  const double wp = 2.0;  // in phase C
  std::vector<double> w;
  for (double v = 0; v < wp; v += 0.01) w.push_back(v);
  w.push_back(kW1), w.push_back(kW1 + kDf), w.push_back(wp);
  std::sort(w.begin(), w.end());
  // Trapezoid ∫F dΔ: exact for a piecewise-linear F(Δ) with its kinks on the nodes.
  double work = 0, d0 = 0, f0 = 0;
  for (double v : w) {
    const double d = v / c, f = at(b, d);
    work += 0.5 * (f + f0) * (d - d0);
    d0 = d, f0 = f;
  }
  // ∫F' dw of the fibre law: the areas under the envelope.
  const double fp = envelope(wp, le);
  const double fibre_work = 0.5 * kF1 * kW1 + 0.5 * (kF1 + kF2) * kDf + 0.5 * (kF2 + fp) * (wp - kW1 - kDf);
  EXPECT_NEAR(work, fibre_work, 1e-12 * fibre_work);
  // Elastic energy at the top: ½ k(s) (w − s)², and unloading to zero force gives it back.
  const double s = slip(wp, le), k = stiffness(s);
  const double e = 0.5 * k * (wp - s) * (wp - s);
  EXPECT_NEAR(b.sim->potential_energy(), e, 1e-12 * e);
  double back = 0;
  d0 = wp / c, f0 = at(b, d0);
  for (int n = 1; n <= 50; ++n) {
    const double wn = wp - (wp - s) * n / 50.0, d = wn / c, f = at(b, d);
    back += 0.5 * (f + f0) * (d0 - d);
    d0 = d, f0 = f;
  }
  EXPECT_NEAR(f0, 0.0, kEps);  // zero force at w = s
  EXPECT_NEAR(back, e, 1e-10 * e);
  EXPECT_LT(b.sim->potential_energy(), 1e-24);
  // What the fibre does not give back is dissipated: loading work minus the elastic part.
  EXPECT_GT(fibre_work - e, 0.5 * fibre_work);
}

// ---- unloading and reloading -------------------------------------------------------------

TEST(FiberPullout, UnloadingFollowsTheCurrentStiffnessKeepsTheSlipAndReloadingRetraces) {
  const double le = embedded(0);
  for (double wtop : {kW1 + 0.5 * kDf, 2.0}) {  // from phase B, from phase C
    auto b = build(scene(""));
    for (double v = 0; v < wtop; v += 0.01) at(b, v);
    const double ftop = at(b, wtop);
    ASSERT_NEAR(ftop, envelope(wtop, le), kEps);
    const double s = slip(wtop, le), k = stiffness(s);
    ASSERT_GT(s, 0.1);
    // Down to zero force at w = s and on into compression, on the line k(s) (w − s).
    double worst = 0;
    for (double v = wtop; v > s - 0.2; v -= 0.01) worst = std::max(worst, std::fabs(at(b, v) - k * (v - s)));
    EXPECT_LT(worst, kEps) << "from w = " << wtop;
    EXPECT_NEAR(at(b, s), 0.0, kEps);
    EXPECT_LT(at(b, s - 0.1), 0.0);  // compression carried with k(s)
    EXPECT_NEAR(at(b, 0.0), -k * s, kEps);  // back at l0 the fibre pushes: the slip stays
    // Reloading retraces the same line to the envelope, then follows the envelope.
    worst = 0;
    for (double v = 0; v <= wtop; v += 0.01) worst = std::max(worst, std::fabs(at(b, v) - k * (v - s)));
    EXPECT_LT(worst, kEps);
    EXPECT_NEAR(at(b, wtop), ftop, kEps);
    EXPECT_NEAR(at(b, wtop + 0.05), envelope(wtop + 0.05, le), kEps);
    EXPECT_EQ(cause(b), 0);
  }
}

// ---- purity of compute(): rejected steps and probes leave no history ------------------------

TEST(FiberPullout, ComputeAloneChangesNoHistory) {
  auto a = build(scene(""));
  auto r = build(scene(""));  // the same path without the probes
  for (double v = 0; v <= 0.3 + 1e-12; v += 0.05) at(a, v), at(r, v);
  // Probes without commit: twice at the same state, in phase C, past full pull-out.
  const double p1 = at(a, 0.2, false), p2 = at(a, 0.2, false);
  EXPECT_EQ(p1, p2);
  EXPECT_NEAR(at(a, 2.0, false), envelope(2.0, 4.0), kEps);  // the trial state is on the envelope
  EXPECT_EQ(at(a, 5.0, false), 0.0);                           // trial: pulled out
  EXPECT_EQ(cause(a), 0);
  // Accepted state at 0.2: unloading from the committed w_max = 0.3, as if no probe had run.
  const double fa = at(a, 0.2), fr = at(r, 0.2);
  EXPECT_EQ(fa, fr);
  const double s = 0.3 - kW1;
  EXPECT_NEAR(fa, stiffness(s) * (0.2 - s), kEps);
  EXPECT_EQ(at(a, 0.3), at(r, 0.3));
  EXPECT_EQ(cause(a), 0);
}

TEST(FiberPullout, ThePipelineCommitsTheHistoryAfterTheCorrector) {
  auto b = build(scene(""));
  const std::string p = b.sim->describe_pipeline();
  const auto h = p.find("V bond history"), c = p.find("IV corrector");
  ASSERT_NE(h, std::string::npos) << p;
  EXPECT_LT(c, h) << p;
  EXPECT_NE(p.find("fiber_pullout", h), std::string::npos) << p;
}

// ---- rigid motion and Newton's third law ----------------------------------------------------

TEST(FiberPullout, RigidMotionGivesNoForceAndForcesAreOppositeAlongTheChord) {
  const double th = 30 * M_PI / 180;
  for (double deg : {90.0, 37.0}) {
    auto b = build(scene(inclined(th, ", angle: 0.3")));
    auto& P = b.world().particles;
    const double a = deg * M_PI / 180, ca = std::cos(a), sa = std::sin(a);
    auto move = [&] {  // rotate about (1.3, −0.7), then translate
      for (std::size_t q = 0; q < P.n; ++q) {
        const double x = P.x[q] - 1.3, y = P.y[q] + 0.7;
        P.x[q] = 1.3 + ca * x - sa * y + 2.9;
        P.y[q] = -0.7 + sa * x + ca * y - 4.1;
      }
    };
    move();
    b.sim->compute_forces();
    for (std::size_t q = 0; q < P.n; ++q) {
      EXPECT_LT(std::fabs(P.fx[q]), kEps) << deg;
      EXPECT_LT(std::fabs(P.fy[q]), kEps) << deg;
    }
    // Stretched along its chord into phase C (history), then moved rigidly: the
    // same chord force, now along the moved chord, equal and opposite at the ends.
    const double ex = P.x[1] - P.x[0], ey = P.y[1] - P.y[0];
    const double w = 1.5, d = w / std::cos(th);
    P.x[1] = P.x[0] + ex * (1 + d / kL0), P.y[1] = P.y[0] + ey * (1 + d / kL0);
    b.sim->compute_forces();
    b.sim->commit_bond_history();
    const double f = b.world().bonds[0].axial_force[0];
    EXPECT_NEAR(f, std::cos(th) * envelope(w, embedded(th)), kEps);
    move();
    b.sim->compute_forces();
    EXPECT_NEAR(b.world().bonds[0].axial_force[0], f, kEps);
    const double nx = P.x[1] - P.x[0], ny = P.y[1] - P.y[0], l = std::hypot(nx, ny);
    EXPECT_NEAR(P.fx[0], f * nx / l, kEps);
    EXPECT_NEAR(P.fy[0], f * ny / l, kEps);
    EXPECT_EQ(P.fx[0] + P.fx[1], 0.0);
    EXPECT_EQ(P.fy[0] + P.fy[1], 0.0);
    const double torque = P.x[0] * P.fy[0] - P.y[0] * P.fx[0] + P.x[1] * P.fy[1] - P.y[1] * P.fx[1];
    EXPECT_LT(std::fabs(torque), 1e-12);
  }
}

// ---- ends of a fibre: rupture and sudden pull-out -------------------------------------------

TEST(FiberPullout, RuptureJustPastTheForceAlongTheFibreBreaksJustShortDoesNot) {
  const double rup = 0.05;  // below F1: reached in phase A, at w = rup / k_f
  for (double deg : {0.0, 30.0}) {
    const double th = deg * M_PI / 180, c = std::cos(th);
    const std::string model = deg > 0 ? inclined(th) : "";
    const std::string law = kLaw + ", rupture_force: " + num(rup);
    auto below = build(scene(model, law));
    at(below, rup / kKf / c * kDown);
    EXPECT_EQ(cause(below), 0) << deg;
    EXPECT_TRUE(below.world().breaks.empty());
    auto above = build(scene(model, law));
    const double f = at(above, rup / kKf / c * kUp);
    // The rupture force is the fibre's F', not the chord force F = F' cos Θ < F'.
    EXPECT_NEAR(f, rup * c * kUp, kEps);
    EXPECT_EQ(cause(above), code(BreakCause::FiberRupture)) << deg;
    ASSERT_EQ(above.world().breaks.size(), 1u);
    EXPECT_EQ(above.world().break_causes.name(above.world().breaks[0].cause), "fiber_rupture");
    EXPECT_EQ(at(above, 0.5), 0.0);
  }
  // A rupture force above F1 is never reached: the fibre pulls out instead.
  auto strong = build(scene("", kLaw + ", rupture_force: 0.2"));
  for (double v = 0; v <= 4.0; v += 0.01) at(strong, v);
  at(strong, 4.0);
  EXPECT_EQ(cause(strong), code(BreakCause::PullOut));
}

TEST(FiberPullout, CutoffSlipEndsTheFibreSuddenlyInPhaseBAndC) {
  const double le = embedded(0);
  for (double cut : {0.3, 2.0}) {  // slip in B (< d_f = 0.5) and in C
    // Opening where the slip reaches the cut-off: s + F_env/k(s) on the envelope.
    const double wc = cut < kDf ? kW1 + cut : cut + kF2 * (1 - (cut - kDf) / (le - kDf)) / (kR * kKf);
    const std::string law = kLaw + ", cutoff_slip: " + num(cut);
    auto b = build(scene("", law));
    for (double v = 0; v < wc * kDown; v += 0.01) at(b, v);
    const double f = at(b, wc * kDown);
    EXPECT_EQ(cause(b), 0) << cut;
    EXPECT_GT(f, 0.3 * kF2) << cut;  // still carrying load: the end is sudden
    at(b, wc * kUp);
    EXPECT_EQ(cause(b), code(BreakCause::PullOut)) << cut;
    EXPECT_EQ(at(b, wc), 0.0);
  }
}

// ---- Weibull-randomised parameters ---------------------------------------------------------

namespace {
// n fibres, debond strain Weibull(scale 0.01, shape 4), F2/F1 = 1 and a long hook
// (d_f = 3.5): at w = 0.4 every fibre is in phase B, where with r = 1 the force is F1
// exactly (w1 = 8 ε1 < 0.4 unless ε1 > 0.05, probability exp(−5⁴) per fibre). Returns
// the per-fibre forces, then (after commit) those unloaded to 0.2.
std::vector<double> debond_forces(int threads, std::size_t n) {
  omp_set_num_threads(threads);
  auto b = build(scene(", n: " + std::to_string(n),
                       "E: 1000.0, width: 0.01, cell_size: 1.0, debond_strain: {weibull: {scale: 0.01, shape: 4}}, "
                       "force_ratio: 1.0, hook_slip: 3.5"));
  auto& P = b.world().particles;
  auto set = [&](double d) {
    for (std::size_t k = 0; k < n; ++k) P.x[2 * k + 1] = P.x[2 * k] + kL0 + d;
    b.sim->compute_forces();
  };
  set(0.4);
  std::vector<double> out = b.world().bonds[0].axial_force;
  b.sim->commit_bond_history();
  set(0.2);
  out.insert(out.end(), b.world().bonds[0].axial_force.begin(), b.world().bonds[0].axial_force.end());
  omp_set_num_threads(1);
  return out;
}
}  // namespace

TEST(FiberPullout, WeibullDebondStrainGivesWeibullF1IdenticalForAnyThreadCount) {
  // n above the parallel grain (4096), so 4 threads really split the loop.
  const std::size_t n = 5000;
  const auto one = debond_forces(1, n);
  std::vector<double> f1(one.begin(), one.begin() + n);
  for (auto& f : f1) f /= 10.0;  // ε1 = F1 / (E_f h_f)
  std::sort(f1.begin(), f1.end());
  double d = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double cdf = 1 - std::exp(-std::pow(f1[k] / 0.01, 4.0));
    d = std::max({d, cdf - double(k) / n, double(k + 1) / n - cdf});
  }
  // Kolmogorov–Smirnov at 1 %: 1.628 / sqrt(n) (as test_weibull).
  EXPECT_LT(d, 1.628 / std::sqrt(double(n)));
  EXPECT_LT(f1.back(), 0.05);  // every fibre was in phase B at w = 0.4
  EXPECT_GT(f1.front(), 0.0);
  const auto four = debond_forces(4, n);
  EXPECT_EQ(one, four);  // bit for bit, the unloaded (history) forces included
}

// ---- refused parameters -------------------------------------------------------------------

TEST(FiberPullout, BadParametersAreRefusedNamingTheKey) {
  std::string e = build_error(scene("", "E: 1000.0, width: 0.01, cell_size: 1.0, debond_strain: 0.01, "
                                        "force_ratio: 1.5, hook_slip: 0.5"));
  EXPECT_NE(e.find("bonds[0].force_ratio"), std::string::npos) << e;
  // Weibull draws of F2/F1 past 1 are refused per fibre.
  e = build_error(scene(", n: 50", "E: 1000.0, width: 0.01, cell_size: 1.0, debond_strain: 0.01, "
                                   "force_ratio: {weibull: {scale: 2.0, shape: 2}}, hook_slip: 0.5"));
  EXPECT_NE(e.find("force_ratio: fibre"), std::string::npos) << e;
  EXPECT_NE(e.find("outside (0, 1]"), std::string::npos) << e;
  // Snap-back: L_e − d_f = 4 − 3.9 = 0.1 ≤ w1 = 0.02 · 8 = 0.16.
  e = build_error(scene("", "E: 1000.0, width: 0.01, cell_size: 1.0, debond_strain: 0.02, force_ratio: 0.4, "
                            "hook_slip: 3.9"));
  EXPECT_NE(e.find("debond_strain: fibre 0"), std::string::npos) << e;
  EXPECT_NE(e.find("snaps back"), std::string::npos) << e;
  // Just clear of it (0.1 > w1 = 0.08) builds.
  EXPECT_EQ(build_error(scene("", "E: 1000.0, width: 0.01, cell_size: 1.0, debond_strain: 0.01, force_ratio: 0.4, "
                                  "hook_slip: 3.9")),
            "");
  // The hook longer than the embedded half (d_f = 4.5 ≥ L_e = 4).
  e = build_error(scene("", "E: 1000.0, width: 0.01, cell_size: 1.0, debond_strain: 0.01, force_ratio: 0.4, "
                            "hook_slip: 4.5"));
  EXPECT_NE(e.find("hook_slip: fibre 0"), std::string::npos) << e;
  // Widths: one source, the model's or the law's.
  const std::string nowidth = "E: 1000.0, cell_size: 1.0, debond_strain: 0.01, force_ratio: 0.4, hook_slip: 0.5";
  e = build_error(scene("", nowidth));
  EXPECT_NE(e.find("give width"), std::string::npos) << e;
  e = build_error(scene(", width: 0.01", kLaw));
  EXPECT_NE(e.find(".width: the model gives every fibre"), std::string::npos) << e;
  // No fibres at all (fibre content 0): nothing to refuse, with the model's widths or the law's.
  auto none = build(scene(", n: 0, width: 0.01", nowidth));
  EXPECT_EQ(none.world().bonds[0].size(), 0u);
  EXPECT_EQ(build_error(scene(", n: 0", kLaw)), "");
  // The model's width is used: the same curve as the law's own width.
  auto m = build(scene(", width: 0.01", nowidth));
  EXPECT_NEAR(at(m, kW1), kF1, 1e-12 * kF1);
}

// ---- a dynamic run --------------------------------------------------------------------------

TEST(FiberPullout, DynamicPullStaysFiniteAndEndsWithTheFibrePulledOut) {
  namespace fs = std::filesystem;
  // End i clamped; end j (mass 1) pulled through a spring k = 10 whose far end moves
  // at 0.2: the fibre (ω ≈ √11.25 ≈ 3.4, Δt ω ≈ 0.03) opens to L_e = 4 by t ≈ 20.
  auto b = build(scene(", puller: true", "family: fibres, " + kLaw + "}, {type: central_spring, family: puller, k: 10.0",
                       "loading:\n"
                       "  - {type: velocity, group: {name: left}, v: [0, 0]}\n"
                       "  - {type: velocity, group: {name: pull}, v: [0.2, 0]}\n"
                       "damping: {type: viscous, gamma: 0.5}\n"
                       "integrator: {type: velocity_verlet, dt: 0.01}\n"
                       "output: [{type: csv, every: 100}]\n"
                       "stop: {max_time: 100.0, broken_in_two: true, check_every: 1}\n"));
  const std::string dir = (fs::temp_directory_path() / "fracdem_fiber_pullout_dynamic").string();
  const auto r = fracdem::test::run_quiet(b, dir);
  EXPECT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  EXPECT_EQ(r.stop_reason, "broken in two");
  const auto& P = b.world().particles;
  for (std::size_t q = 0; q < P.n; ++q) {
    EXPECT_TRUE(std::isfinite(P.x[q]) && std::isfinite(P.vx[q]) && std::isfinite(P.y[q])) << q;
    EXPECT_EQ(P.y[q], P.y0[q]);  // a pull along x stays on x
  }
  EXPECT_EQ(cause(b), code(BreakCause::PullOut));
  EXPECT_EQ(b.world().bonds[1].broken[0], 0);  // the spring is intact
  // It ended when the opening reached L_e = 4, about t = (4 + F/k)/0.2 ≈ 20.
  EXPECT_GT(b.world().time, 19.0);
  EXPECT_LT(b.world().time, 22.0);
  std::ifstream f(dir + "/breaks.csv");
  std::string line, last;
  std::getline(f, line);
  while (std::getline(f, line)) last = line;
  EXPECT_EQ(last.substr(last.rfind(',') + 1), "pullout") << last;
  fs::remove_all(dir);
}
