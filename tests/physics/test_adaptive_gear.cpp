// Adaptive step of integrator/gear5 (docs/physics.md "Adaptive step"). The
// estimate of a step is the largest correction c0 |Δ| of a free coordinate; on
// smooth motion it scales as Δt⁶ and the next step is
// Δt · clamp(safety (tolerance / e)^(1/6), shrink, grow) within [dt_min, dt_max].
//
// Most checks drive the plugin directly: a World built by hand, the plugin
// created from its descriptor, and the test's own forces between predict and
// correct, in the kernel's order (predict, clock, forces, correct, next_dt).
// The oscillators: 16 particles of mass 1, each coordinate tied to the origin
// by its own linear spring k, x_i(0) = A cos φ_i, v_i(0) = -A ω sin φ_i with the
// 32 phases φ_i = 2π i / 32 spread over the cycle, so that at any time some
// coordinate is near a turning point and the largest estimate hardly varies
// along the cycle. The exact solution is piecewise harmonic.

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <regex>
#include <sstream>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::build;

namespace {

constexpr int kParticles = 16;
constexpr int kCoords = 2 * kParticles;
constexpr double kA = 1.0;

struct Control {
  double dt = 1e-5, tolerance = 1e-8, dt_min = 1e-7, dt_max = 1.0;
  double grow = 1.2, shrink = 0.5, safety = 0.875, c0 = 3.0 / 16.0;  // the schema defaults
  bool adaptive = true;
};

fracdem::Params gear_params(const Control& c) {
  fracdem::Params p("integrator");
  p.set("dt", c.dt);
  p.set("c0", c.c0);
  p.set("grow", c.grow);
  p.set("shrink", c.shrink);
  p.set("safety", c.safety);
  p.set("reject", false);  // these tests drive predict/correct themselves, without the kernel's redo
  if (c.adaptive) {
    p.set("tolerance", c.tolerance);
    p.set("dt_min", c.dt_min);
    p.set("dt_max", c.dt_max);
  }
  return p;
}

double phase(int i) { return 2 * M_PI * i / kCoords; }

// The plugin on a hand-built world of independent oscillators of stiffness k.
struct Driver {
  fracdem::PluginCatalog catalog;
  std::unique_ptr<fracdem::Integrator> gear;
  fracdem::World w;
  double k = 1.0;
  double estimate = 0;  // the last step's max |x_corrected - x_predicted| = c0 |Δ|
  int worst = -1;       // and the coordinate where it was (2p for x, 2p + 1 for y)

  explicit Driver(const Control& c, double amplitude_of_y5 = kA) {
    const auto& info = catalog.get("integrator", "gear5");
    gear.reset(dynamic_cast<fracdem::Integrator*>(info.descriptor->create(gear_params(c))));
    auto& P = w.particles;
    P.resize(kParticles);
    for (int p = 0; p < kParticles; ++p) {
      P.mass[p] = 1.0;
      P.inv_mass_x[p] = P.inv_mass_y[p] = 1.0;
      P.radius[p] = 0.1;
      const double ax = kA, ay = p == 5 ? amplitude_of_y5 : kA;
      P.x[p] = ax * std::cos(phase(2 * p));
      P.vx[p] = -ax * std::sin(phase(2 * p));
      P.y[p] = ay * std::cos(phase(2 * p + 1));
      P.vy[p] = -ay * std::sin(phase(2 * p + 1));
    }
    w.dt = gear->initial_dt();
    forces();
    gear->init(w);
  }
  void forces() {
    auto& P = w.particles;
    for (int p = 0; p < kParticles; ++p) P.fx[p] = -k * P.x[p], P.fy[p] = -k * P.y[p];
  }
  // One step of the kernel's pipeline; returns the step taken.
  double step() {
    auto& P = w.particles;
    const double h = w.dt;
    gear->predict(w);
    const std::vector<double> xp = P.x, yp = P.y;
    w.time += h;
    ++w.step;
    forces();
    gear->correct(w);
    estimate = 0;
    for (int p = 0; p < kParticles; ++p) {
      const double ex = std::fabs(P.x[p] - xp[p]), ey = std::fabs(P.y[p] - yp[p]);
      if (ex > estimate) estimate = ex, worst = 2 * p;
      if (ey > estimate) estimate = ey, worst = 2 * p + 1;
    }
    w.dt = gear->next_dt(w);
    return h;
  }
  // Restarts the history from the current forces (what init does at t = 0), with a first step h.
  void restart(double h) {
    w.dt = h;
    forces();
    gear->init(w);
  }
  double coord(int i) const { return i % 2 ? w.particles.y[i / 2] : w.particles.x[i / 2]; }
};

// Exact x_i(t) when the stiffness is k1 until t1, k2 until t2 and k1 after.
double exact(int i, double t, double t1, double t2, double k1, double k2) {
  const double w1 = std::sqrt(k1), w2 = std::sqrt(k2);
  auto adv = [](double& x, double& v, double w, double s) {
    const double c = std::cos(w * s), sn = std::sin(w * s), x0 = x;
    x = x0 * c + v / w * sn;
    v = -x0 * w * sn + v * c;
  };
  double x = kA * std::cos(phase(i)), v = -kA * w1 * std::sin(phase(i));
  adv(x, v, w1, std::min(t, t1));
  if (t > t1) adv(x, v, w2, std::min(t, t2) - t1);
  if (t > t2) adv(x, v, w1, t - t2);
  return x;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct JumpRun {
  std::vector<double> t, h, est, err;
  std::size_t n_pre = 0, n_mid = 0;  // steps up to t1 and in (t1, t2]
};

// k = 1 until t1 = 10, 100 until t2, 1 after, until T = t2 + 10. t2 - t1 is 8
// periods of the stiff oscillation, so the state at t2 is the one at t1 and
// the amplitudes after t2 are those before t1. Steps land on t1 and t2; with
// `announce` the history is restarted there with a step of 1e-5, as a caller
// that knows of the discontinuity would do; without, the step runs on.
JumpRun jump_run(double tol, bool announce) {
  const double k1 = 1.0, k2 = 100.0, t1 = 10.0, t2 = t1 + 8 * 2 * M_PI / 10.0, T = t2 + 10.0;
  Control c;
  c.tolerance = tol;
  Driver d(c);
  JumpRun r;
  while (d.w.time < T - 1e-12) {
    const double want = d.w.dt, t = d.w.time;
    double event = -1;
    for (double e : {t1, t2, T})
      if (t < e - 1e-12 && t + want >= e - 1e-12) {
        d.w.dt = e - t;
        event = e;
        break;
      }
    const double h = d.step();
    r.t.push_back(d.w.time);
    r.h.push_back(h);
    r.est.push_back(d.estimate);
    double err = 0;
    for (int i = 0; i < kCoords; ++i) err = std::max(err, std::fabs(d.coord(i) - exact(i, d.w.time, t1, t2, k1, k2)));
    r.err.push_back(err);
    if (d.w.time <= t1 + 1e-12) r.n_pre = r.t.size();
    else if (d.w.time <= t2 + 1e-12) r.n_mid = r.t.size() - r.n_pre;
    if (event == t1 || event == t2) {
      d.k = event == t1 ? k2 : k1;
      if (announce) d.restart(1e-5);
      else d.w.dt = want;  // the step the control had asked for
    }
  }
  return r;
}

// Median step over [a, b].
double median_step(const JumpRun& r, double a, double b) {
  std::vector<double> hs;
  for (std::size_t s = 0; s < r.t.size(); ++s)
    if (r.t[s] > a && r.t[s] <= b) hs.push_back(r.h[s]);
  return median(hs);
}

}  // namespace

TEST(AdaptiveGear, StepFollowsAStiffnessJumpByTheFrequencyRatio) {
  // For a harmonic mode the estimate depends only on ωΔt and the amplitude, so
  // with the amplitude unchanged a stiffness 100 times larger asks for a step
  // √100 = 10 times smaller, whatever the order of the estimate. Each accepted
  // step adds to the global error about as much as its estimate (mostly as a
  // phase error, which adds up linearly): the bound is N · tolerance after N steps.
  const double t1 = 10.0, t2 = t1 + 8 * 2 * M_PI / 10.0;
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    const JumpRun r = jump_run(tol, true);
    const std::size_t n = r.t.size();
    const double pre = median_step(r, 5.0, t1), mid = median_step(r, t1 + 2.5, t2), post = median_step(r, t2 + 5, 1e9);
    double err_pre = 0, err_all = 0, worst_est = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (s < r.n_pre) err_pre = std::max(err_pre, r.err[s]);
      err_all = std::max(err_all, r.err[s]);
      if (r.t[s] > 1.0) worst_est = std::max(worst_est, r.est[s]);
    }
    std::printf("tolerance %g: %zu steps (%zu before the jump, %zu stiff); median dt %.4g / %.4g / %.4g, ratios %.3f "
                "and %.3f; error before the jump %.3g = %.3f N tol, over the run %.3g = %.3f N tol; largest "
                "estimate after t = 1: %.3f tol\n",
                tol, n, r.n_pre, r.n_mid, pre, mid, post, pre / mid, post / mid, err_pre, err_pre / (r.n_pre * tol),
                err_all, err_all / (n * tol), worst_est / tol);
    EXPECT_NEAR(pre / mid, 10.0, 1.0) << "tolerance " << tol;
    EXPECT_NEAR(post / mid, 10.0, 1.0) << "the step grows back; tolerance " << tol;
    EXPECT_LT(err_pre, 0.1 * r.n_pre * tol) << "tolerance " << tol;
    EXPECT_LT(err_all, n * tol) << "tolerance " << tol;
    EXPECT_LT(worst_est, 1.5 * tol) << "accepted steps stay near the tolerance; tolerance " << tol;
  }
}

TEST(AdaptiveGear, AnUnannouncedJumpCostsOneUncontrolledStep) {
  // Steps over the tolerance are accepted (the kernel has evaluated forces and
  // fracture on them; there is no rollback). The first step after a jump the
  // integrator is not told of is taken with the old step and an acceleration
  // 100 times the one its history extrapolates: its estimate exceeds the
  // tolerance by orders of magnitude, and so does its error, which no later
  // step removes. The control then shrinks the step by at most `shrink` per step.
  const double tol = 1e-8;
  const JumpRun r = jump_run(tol, false);
  const std::size_t j = r.n_pre;  // the first step after t1
  std::printf("unannounced jump: estimate %.3g = %.3g tol at the first stiff step, error %.3g before, %.3g after\n",
              r.est[j], r.est[j] / tol, r.err[j - 1], *std::max_element(r.err.begin() + j, r.err.begin() + j + r.n_mid));
  EXPECT_GT(r.est[j], 1e4 * tol);
  for (std::size_t s = j; s < j + 6; ++s) EXPECT_GE(r.h[s + 1], 0.5 * r.h[s] * (1 - 1e-12)) << "step " << s;
  std::size_t back = j + 1;
  while (back < j + r.n_mid && r.est[back] > tol) ++back;
  std::printf("back within the tolerance %zu steps after the jump\n", back - j);
  EXPECT_LT(back - j, 25u) << "the estimate is back within the tolerance after a few steps";
  EXPECT_GT(*std::max_element(r.err.begin() + j, r.err.begin() + j + r.n_mid), 1e3 * tol);
}

TEST(AdaptiveGear, BelowDtMinTheRunStopsNamingTheCoordinate) {
  // Particle 5's y oscillates with 100 times the amplitude of the others: its
  // estimate is the largest. From dt = 4 dt_min the control halves the step
  // twice (the shrink limit) and then, at dt_min with the estimate still over
  // the tolerance, stops.
  Control c;
  c.dt = 0.04;
  c.dt_min = 0.01;
  c.tolerance = 1e-12;
  Driver d(c, 100.0);
  std::vector<double> steps;
  std::string msg;
  try {
    for (int s = 0; s < 10; ++s) steps.push_back(d.step());
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  std::printf("%s\n", msg.c_str());
  ASSERT_FALSE(msg.empty()) << "the run must stop";
  // 0.04 and 0.02 completed; the third step, at 0.01, ends in the stop.
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_DOUBLE_EQ(d.w.dt, 0.01);
  EXPECT_EQ(d.worst, 11) << "particle 5, y";
  EXPECT_TRUE(std::regex_search(msg, std::regex("gear5: at step 3 \\(t = 0\\.07\\)"))) << msg;
  EXPECT_NE(msg.find("particle 5, coordinate y"), std::string::npos) << msg;
  EXPECT_NE(msg.find("dt_min = 0.01"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Likely cause: a contact or bond"), std::string::npos) << msg;
  EXPECT_NE(msg.find("blow-up"), std::string::npos) << msg;
}

TEST(AdaptiveGear, FirstStepOutsideTheRangeIsABuildError) {
  int status;
  const fs::path dir = fs::temp_directory_path() / ("fracdem_adaptive_range_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "fracdem: 1\n"
                                   "model: {type: triangular_lattice, nx: 4, ny: 2, spacing: 1.0, fibre_fraction: 0.6, density: 1.0}\n"
                                   "bonds: [{type: central_spring, k: 1.0}]\n"
                                   "integrator: {type: gear5, dt: 0.5, tolerance: 1.0e-6, dt_min: 0.01, dt_max: 0.1}\n"
                                   "stop: {max_steps: 1}\n";
  const std::string out = fracdem::test::run_command(
      fracdem::test::fracdem_binary() + " check " + (dir / "s.yaml").string(), status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("integrator.dt: the first step 0.5 must lie between dt_min = 0.01 and dt_max = 0.1"),
            std::string::npos)
      << out;
  // tolerance without its limits, and a limit without tolerance, are scene errors.
  std::ofstream(dir / "s.yaml") << "fracdem: 1\n"
                                   "model: {type: triangular_lattice, nx: 4, ny: 2, spacing: 1.0, fibre_fraction: 0.6, density: 1.0}\n"
                                   "bonds: [{type: central_spring, k: 1.0}]\n"
                                   "integrator: {type: gear5, dt: 0.05, tolerance: 1.0e-6, dt_max: 0.1}\n"
                                   "stop: {max_steps: 1}\n";
  const std::string out2 = fracdem::test::run_command(
      fracdem::test::fracdem_binary() + " check " + (dir / "s.yaml").string(), status);
  EXPECT_EQ(status, 2) << out2;
  EXPECT_NE(out2.find("'tolerance' needs 'dt_min'"), std::string::npos) << out2;
  std::ofstream(dir / "s.yaml") << "fracdem: 1\n"
                                   "model: {type: triangular_lattice, nx: 4, ny: 2, spacing: 1.0, fibre_fraction: 0.6, density: 1.0}\n"
                                   "bonds: [{type: central_spring, k: 1.0}]\n"
                                   "integrator: {type: gear5, dt: 0.05, dt_min: 0.01}\n"
                                   "stop: {max_steps: 1}\n";
  const std::string out3 = fracdem::test::run_command(
      fracdem::test::fracdem_binary() + " check " + (dir / "s.yaml").string(), status);
  EXPECT_EQ(status, 2) << out3;
  EXPECT_NE(out3.find("'dt_min' needs 'tolerance'"), std::string::npos) << out3;
  fs::remove_all(dir);
}

namespace {

// A free beam lattice with rotations and damping, perturbed; no loading, so the
// kernel's step is predict, forces, correct.
std::string beams(const std::string& integrator) {
  return "fracdem: 1\nseed: 4\n"
         "model: {type: square_lattice, nx: 8, ny: 6, spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.3}]\n"
         "integrator: " + integrator + "\n"
         "damping: {type: viscous, gamma: 0.05}\n"
         "stop: {max_steps: 1}\n";
}

void perturb(fracdem::ParticleState& P) {
  for (std::size_t p = 0; p < P.n; ++p) {
    P.x[p] += 0.01 * std::sin(1.3 * p);
    P.y[p] += 0.01 * std::cos(0.7 * p);
    P.theta[p] += 0.02 * std::sin(2.1 * p);
  }
}

std::vector<double> snapshot(const fracdem::ParticleState& P) {
  std::vector<double> s;
  for (const auto* c : {&P.x, &P.y, &P.vx, &P.vy, &P.theta, &P.omega}) s.insert(s.end(), c->begin(), c->end());
  return s;
}

}  // namespace

TEST(AdaptiveGear, FixedStepIsTheRecurrenceItAlwaysWas) {
  // The plugin without tolerance against the fixed-step recurrence as it stood
  // before the adaptive step (copied here), on the kernel's own forces.
  const double dt = 0.05;
  auto a = build(beams("{type: gear5, dt: 0.05}"));
  auto ref = build(beams("{type: gear5, dt: 0.05}"));
  perturb(a.world().particles);
  perturb(ref.world().particles);
  for (int s = 0; s < 300; ++s) a.sim->step();

  ref.sim->prepare();
  auto& P = ref.world().particles;
  const std::size_t n = P.n;
  double* pos[3] = {P.x.data(), P.y.data(), P.theta.data()};
  double* vel[3] = {P.vx.data(), P.vy.data(), P.omega.data()};
  const double* frc[3] = {P.fx.data(), P.fy.data(), P.torque.data()};
  const double* inv[3] = {P.inv_mass_x.data(), P.inv_mass_y.data(), P.inv_inertia.data()};
  std::vector<double> r[4];
  for (auto& v : r) v.assign(3 * n, 0.0);
  const double h = dt, h2 = 0.5 * dt * dt, ih = 1.0 / dt;
  for (int c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < n; ++p) r[0][c * n + p] = h2 * frc[c][p] * inv[c][p];
  const double c0 = 3.0 / 16.0, c1 = 251.0 / 360.0, c3 = 11.0 / 18.0, c4 = 1.0 / 6.0, c5 = 1.0 / 60.0;
  for (int s = 0; s < 300; ++s) {
    for (int c = 0; c < 3; ++c)
      for (std::size_t p = 0; p < n; ++p) {
        double *x = pos[c], *v = vel[c], *r2 = &r[0][c * n], *r3 = &r[1][c * n], *r4 = &r[2][c * n], *r5 = &r[3][c * n];
        const double r1 = v[p] * h;
        x[p] += r1 + r2[p] + r3[p] + r4[p] + r5[p];
        v[p] = (r1 + 2 * r2[p] + 3 * r3[p] + 4 * r4[p] + 5 * r5[p]) * ih;
        r2[p] += 3 * r3[p] + 6 * r4[p] + 10 * r5[p];
        r3[p] += 4 * r4[p] + 10 * r5[p];
        r4[p] += 5 * r5[p];
      }
    ref.world().time += dt;
    ++ref.world().step;
    ref.sim->compute_forces();
    for (int c = 0; c < 3; ++c)
      for (std::size_t p = 0; p < n; ++p) {
        double *x = pos[c], *v = vel[c], *r2 = &r[0][c * n], *r3 = &r[1][c * n], *r4 = &r[2][c * n], *r5 = &r[3][c * n];
        const double d = h2 * frc[c][p] * inv[c][p] - r2[p];
        x[p] += c0 * d;
        v[p] += c1 * d * ih;
        r2[p] += d;
        r3[p] += c3 * d;
        r4[p] += c4 * d;
        r5[p] += c5 * d;
      }
  }
  const auto sa = snapshot(a.world().particles), sr = snapshot(P);
  ASSERT_EQ(sa.size(), sr.size());
  EXPECT_EQ(std::memcmp(sa.data(), sr.data(), sa.size() * sizeof(double)), 0);
  EXPECT_EQ(a.world().dt, dt);

  // With a tolerance that never binds and dt_min = dt_max = dt the step cannot
  // change: the adaptive path then reproduces the fixed step bit for bit.
  auto b = build(beams("{type: gear5, dt: 0.05, tolerance: 1.0e9, dt_min: 0.05, dt_max: 0.05}"));
  perturb(b.world().particles);
  for (int s = 0; s < 300; ++s) b.sim->step();
  const auto sb = snapshot(b.world().particles);
  EXPECT_EQ(std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double)), 0);
}

TEST(AdaptiveGear, StepSizeAndStateAreTheSameForOneAndTwoThreads) {
  // 6000 particles (above fracdem::kParallelGrain: the loops and the reduction
  // of the estimate run on the team), pulled, damped and breaking.
  const std::string scene = fracdem::test::lattice(100, 60) +
                            "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}}}]\n"
                            "integrator: {type: gear5, dt: 0.01, tolerance: 1.0e-7, dt_min: 1.0e-4, dt_max: 0.1}\n"
                            "loading:\n"
                            "  - {type: velocity, group: {x_below: 0.75}, v: [-0.01, 0], dofs: x}\n"
                            "  - {type: velocity, group: {x_above: 98.75}, v: [0.01, 0], dofs: x}\n"
                            "damping: {type: viscous, gamma: 0.01}\n"
                            "stop: {max_steps: 1}\n";
  std::vector<double> dts[2], state[2];
  std::size_t broken[2];
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    auto b = build(scene);
    for (int s = 0; s < 600; ++s) {
      b.sim->step();
      dts[threads - 1].push_back(b.world().dt);
    }
    const auto& P = b.world().particles;
    for (const auto* c : {&P.x, &P.y, &P.vx, &P.vy}) state[threads - 1].insert(state[threads - 1].end(), c->begin(), c->end());
    broken[threads - 1] = b.world().broken_count();
  }
  omp_set_num_threads(1);
  const auto [lo, hi] = std::minmax_element(dts[0].begin(), dts[0].end());
  std::printf("600 adaptive steps: dt from %.4g to %.4g, %zu broken bonds, t = %.4g\n", *lo, *hi, broken[0],
              std::accumulate(dts[0].begin(), dts[0].end() - 1, 0.01));
  EXPECT_LT(*lo, 0.5 * *hi) << "the step must actually vary for the comparison to mean anything";
  EXPECT_GT(broken[0], 0u);
  EXPECT_EQ(broken[0], broken[1]);
  EXPECT_EQ(std::memcmp(dts[0].data(), dts[1].data(), dts[0].size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}

TEST(AdaptiveGear, RunnerStopsAtDtMinWithExitStatus3AndValidFiles) {
  // ω_max Δt = √6 · 0.3 = 0.73, where the Gear recurrence grows (its spectral
  // radius exceeds 1 above ω Δt = 0.313 with c0 = 3/16): with dt_min = dt the
  // control cannot shrink the step, the estimate passes the tolerance and the
  // run stops, well before the state is non-finite.
  const fs::path dir = fs::temp_directory_path() / ("fracdem_adaptive_stop_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "fracdem: 1\nseed: 3\n"
                                   "model: {type: triangular_lattice, nx: 30, ny: 16, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
                                   "bonds: [{type: central_spring, k: 1.0}]\n"
                                   "integrator: {type: gear5, dt: 0.3, tolerance: 1.0e-3, dt_min: 0.3, dt_max: 0.3}\n"
                                   "loading:\n"
                                   "  - {type: velocity, group: {x_below: 0.25}, v: [-2.0e-3, 0], dofs: x}\n"
                                   "  - {type: velocity, group: {x_above: 29.25}, v: [2.0e-3, 0], dofs: x}\n"
                                   "output: [{type: csv, every: 10}, {type: vtk, every: 50}]\n"
                                   "stop: {max_steps: 20000}\n";
  int status;
  const fs::path out = dir / "out";
  const std::string log = fracdem::test::run_command(
      fracdem::test::fracdem_binary() + " run " + (dir / "s.yaml").string() + " --quiet --out " + out.string(), status);
  std::printf("%s", log.c_str());
  EXPECT_EQ(status, 3) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("gear5: at step ([0-9]+) \\(t = [0-9.e+-]+\\) the local error "
                                                   "estimate .* particle [0-9]+, coordinate [xy]")))
      << log;
  const long failed_at = std::stol(m[1]);
  EXPECT_GT(failed_at, 100) << "the run must get somewhere before it stops";
  EXPECT_NE(log.find("dt_min = 0.3"), std::string::npos) << log;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string json = slurp(out / "run.json");
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
  EXPECT_NE(json.find("gear5: at step"), std::string::npos) << json;
  // The index is complete and every frame it names exists.
  const std::string pvd = slurp(out / "scene.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << pvd;
  int frames = 0;
  const std::regex file_re("file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), file_re); it != std::sregex_iterator(); ++it, ++frames)
    EXPECT_TRUE(fs::exists(out / (*it)[1].str())) << (*it)[1].str();
  EXPECT_GT(frames, 2);
  // observables.csv: a row every 10 steps and the state that failed as the last one.
  std::ifstream csv(out / "observables.csv");
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time,step,dt", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) last = line, ++rows;
  EXPECT_GT(rows, 10);
  std::stringstream ls(last);
  std::string time, step, dt;
  std::getline(ls, time, ',');
  std::getline(ls, step, ',');
  std::getline(ls, dt, ',');
  EXPECT_EQ(std::stol(step), failed_at);
  EXPECT_DOUBLE_EQ(std::stod(dt), 0.3);
  fs::remove_all(dir);
}

TEST(AdaptiveGear, EstimateScalesAsTheSixthPowerOfTheStep) {
  // At a fixed step (no tolerance) the largest c0 |Δ| over the second half of
  // the run, once the start has died out: halving Δt divides it by 2⁶ = 64,
  // the exponent the control law uses.
  double late[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    Control c;
    c.adaptive = false;
    c.dt = k == 0 ? 0.05 : 0.025;
    Driver d(c);
    while (d.w.time < 20.0 - 0.5 * c.dt) {
      d.step();
      if (d.w.time > 10.0) late[k] = std::max(late[k], d.estimate);
    }
  }
  std::printf("largest estimate at dt 0.05 and 0.025: %.4g, %.4g, exponent %.3f\n", late[0], late[1],
              std::log2(late[0] / late[1]));
  EXPECT_NEAR(std::log2(late[0] / late[1]), 6.0, 0.1);
}

TEST(AdaptiveGear, StartErrorsLeaveLastingOffsets) {
  // The recurrence of docs/physics.md with no force (the limit of small Δt): a
  // unit error in r_k at the start leaves r1 = Δt δv at 1, 1/2, 0, -1/6 for
  // k = 2..5, and for k = 4 only a position offset of 1/10. These are the
  // offsets that make the kernel's start (r3 = r4 = r5 = 0) second order from a
  // moving state and fourth order from rest at a turning point.
  const double expected_r1[4] = {1.0, 0.5, 0.0, -1.0 / 6.0};
  for (double c0 : {3.0 / 16.0, 3.0 / 20.0}) {
    const double c[6] = {c0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
    for (int k = 2; k <= 5; ++k) {
      double r[6] = {0, 0, 0, 0, 0, 0};
      r[k] = 1;
      for (int s = 0; s < 2000; ++s) {
        r[0] += r[1] + r[2] + r[3] + r[4] + r[5];
        r[1] += 2 * r[2] + 3 * r[3] + 4 * r[4] + 5 * r[5];
        r[2] += 3 * r[3] + 6 * r[4] + 10 * r[5];
        r[3] += 4 * r[4] + 10 * r[5];
        r[4] += 5 * r[5];
        const double d = -r[2];
        for (int j = 0; j < 6; ++j) r[j] += c[j] * d;
      }
      EXPECT_NEAR(r[1], expected_r1[k - 2], 1e-12) << "c0 " << c0 << ", k " << k;
      for (int j = 2; j < 6; ++j) EXPECT_NEAR(r[j], 0.0, 1e-12) << "the parasitic part has died out";
      if (k == 4) {
        EXPECT_NEAR(r[0], 0.1, 1e-12) << "c0 " << c0;
      }
    }
  }
}

TEST(AdaptiveGear, ARotationCountsAsTheArcOfItsSurface) {
  // One particle of radius 2 whose translation is prescribed (inverse mass 0,
  // no estimate) and whose rotation oscillates under a moment -θ: the estimate
  // is radius × c0 |Δθ|, the stop names the rotation.
  Control c;
  c.dt = c.dt_min = 0.01;
  c.tolerance = 1e-12;
  fracdem::PluginCatalog catalog;
  std::unique_ptr<fracdem::Integrator> gear(
      dynamic_cast<fracdem::Integrator*>(catalog.get("integrator", "gear5").descriptor->create(gear_params(c))));
  fracdem::World w;
  auto& P = w.particles;
  P.resize(1);
  P.enable_rotations();
  P.mass[0] = 1.0;
  P.radius[0] = 2.0;
  P.inertia[0] = P.inv_inertia[0] = 1.0;
  P.theta[0] = 1.0;
  w.dt = gear->initial_dt();
  P.torque[0] = -P.theta[0];
  gear->init(w);
  gear->predict(w);
  const double predicted = P.theta[0];
  w.time += w.dt;
  ++w.step;
  P.torque[0] = -P.theta[0];
  gear->correct(w);
  const double expected = 2.0 * std::fabs(P.theta[0] - predicted);
  std::string msg;
  try {
    gear->next_dt(w);
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  std::smatch m;
  ASSERT_TRUE(std::regex_search(msg, m, std::regex("estimate ([0-9.e+-]+) \\(tolerance"))) << msg;
  EXPECT_NEAR(std::stod(m[1]), expected, 1e-5 * expected) << msg;
  EXPECT_NE(msg.find("particle 0, coordinate rotation"), std::string::npos) << msg;
}
