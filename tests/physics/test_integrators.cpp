// Integrators on a harmonic oscillator (docs/physics.md "Time integration"):
// measured convergence orders against what the schemes' error analysis predicts,
// stability limits, what the leapfrog's state velocity means, and thread
// independence.
// The oscillator: particle 1 (mass 1) on a spring k = 1 to particle 0, which a
// velocity loading clamps, so ω = 1 and x(t) = l0 + A cos(t + φ) exactly. The
// motion stays on the spring's axis, where the spring is linear for any
// amplitude below the rest length 1.

#include <omp.h>

#include <cmath>
#include <cstring>

#include "harness.hpp"

using fracdem::test::build;

namespace {

constexpr double kA = 0.01;  // amplitude of the stability checks

std::string oscillator(const std::string& integrator, double dt, const std::string& extra = "") {
  // radius 0.1, density 1/(π 0.01): mass exactly 1 up to rounding in the density text.
  return "fracdem: 1\n"
         "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: 1.0, radius: 0.1, density: 31.830988618379067}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n"
         "integrator: {type: " + integrator + ", dt: " + fracdem::test::num(dt) + extra + "}\n"
         "loading: [{type: velocity, group: {x_below: 0.5}, v: [0, 0]}]\n"
         "stop: {max_steps: 1}\n";
}

struct Case {
  std::string integrator;
  std::string extra;  // more integrator keys, e.g. ", c0: 0.15"
  double amplitude;
  double phase;       // x = A cos(ωt + φ): φ = 0 starts at a turning point, at rest
  // Warm start: the first `warm_steps` steps at dt / warm_div, then dt (the
  // integrator rescales what it stores on the change).
  int warm_div, warm_steps;
  Case(std::string i, std::string e = "", double a = kA, double ph = 0, int wd = 1, int ws = 0)
      : integrator(std::move(i)), extra(std::move(e)), amplitude(a), phase(ph), warm_div(wd), warm_steps(ws) {}
};

// Error in x at time ≈ T against the exact solution, and the largest |x - l0| seen.
// The time is the integrator's own, a count of steps times the step: the
// kernel's clock is a running sum whose rounding would show at small errors.
double error_at(const Case& r, double dt, double T, double* amplitude = nullptr) {
  auto b = build(oscillator(r.integrator, dt, r.extra));
  auto& w = b.world();
  auto& P = w.particles;
  const double omega = std::sqrt(1.0 / P.mass[1]);
  P.x[1] = P.x0[1] + r.amplitude * std::cos(r.phase);
  P.vx[1] = -r.amplitude * omega * std::sin(r.phase);
  const double warm_dt = dt / r.warm_div;
  if (r.warm_steps > 0) w.dt = warm_dt;
  const long warm = r.warm_steps, steps = warm + std::lround((T - warm * warm_dt) / dt);
  double amp = 0;
  for (long s = 0; s < steps; ++s) {
    if (warm > 0 && s == warm) w.dt = dt;
    b.sim->step();
    amp = std::max(amp, std::fabs(P.x[1] - P.x0[1]));
    if (!std::isfinite(amp)) break;
  }
  if (amplitude) *amplitude = amp;
  const double t = warm * warm_dt + (steps - warm) * dt;
  return std::fabs(P.x[1] - P.x0[1] - r.amplitude * std::cos(omega * t + r.phase));
}

double order(const Case& r, double dt, double T = 10.0) {
  return std::log2(error_at(r, dt, T) / error_at(r, dt / 2, T));
}

}  // namespace

TEST(Integrators, VelocityVerletIsSecondOrder) {
  const double p = order({"velocity_verlet"}, 0.1);
  EXPECT_NEAR(p, 2.0, 0.1);
  // The error is Verlet's phase error: the numerical frequency is ω (1 + (ωΔt)²/24),
  // so at T the position is off by A |sin ωT| ωT (ωΔt)²/24 (5.67e-4 A at ωΔt = 0.05, T = 10).
  const double predicted = kA * std::fabs(std::sin(10.0)) * 10.0 * 0.05 * 0.05 / 24.0;
  EXPECT_NEAR(error_at({"velocity_verlet"}, 0.05, 10.0), predicted, 0.02 * predicted);
}

// Gear's global error is the sum of two parts (docs/physics.md, "Order of the
// Gear scheme"). The method's own: the six-value corrector integrates
// polynomials of degree 5 exactly, and the position sequence is of order 5 with
// c0 = 3/16 and of order 6 with c0 = 3/20 for forces that depend on positions
// only. The start's: init() sets r3 = r4 = r5 = 0, and an error ε_k in r_k
// leaves, for ever, a velocity offset ε3 / (2Δt) = Δt² x'''(0)/12 (order 2), a
// position offset ε4 / 10 (order 4) and a velocity offset -ε5 / (6Δt) (order 4).
TEST(Integrators, Gear5OwnOrderIsFiveWithC0ThreeSixteenthsAndSixWithThreeTwentieths) {
  // A warm start removes the start's part: 256 steps at Δt/64 leave start errors
  // 64^k times smaller in r_k, then the step becomes Δt and r2..r5 are rescaled.
  Case g316{"gear5", "", 0.5, 0.0, 64, 256}, g320{"gear5", ", c0: 0.15", 0.5, 0.0, 64, 256};
  const double p316 = order(g316, 0.05), p320 = order(g320, 0.025);
  std::printf("gear5 own order (warm start): c0 = 3/16 %.3f, c0 = 3/20 %.3f\n", p316, p320);
  EXPECT_NEAR(p316, 5.0, 0.2);
  EXPECT_NEAR(p320, 6.0, 0.2);
}

TEST(Integrators, Gear5FromATurningPointIsFourthOrder) {
  // At rest at x = A (φ = 0) x''' and x⁽⁵⁾ vanish, so r3 and r5 start exact and
  // only r4 = 0 is wrong: order 4 once the method's own error is the smaller
  // part. With c0 = 3/20 (own order 6) that holds from Δt = 0.05 on; with 3/16
  // (own order 5) the measured order falls towards 4 from above as Δt shrinks
  // (4.69, 4.53, 4.34, 4.21 from Δt = 0.1 on) until rounding takes over below 0.005.
  const double p320 = order({"gear5", ", c0: 0.15", 0.5}, 0.05);
  const double p316_coarse = order({"gear5", "", 0.5}, 0.1), p316_fine = order({"gear5", "", 0.5}, 0.0125);
  std::printf("gear5 from a turning point: c0 = 3/20 %.3f; c0 = 3/16 %.3f (dt 0.1) %.3f (dt 0.0125)\n", p320,
              p316_coarse, p316_fine);
  EXPECT_NEAR(p320, 4.0, 0.2);
  EXPECT_GT(p316_fine, 4.0);
  EXPECT_LT(p316_fine, 4.45);
  EXPECT_GT(p316_coarse, p316_fine + 0.2) << "the order-5 part fades as the step shrinks";
  // At the same step Gear5 beats Verlet on this smooth problem.
  EXPECT_LT(error_at({"gear5", ", c0: 0.15"}, 0.05, 10.0), error_at({"velocity_verlet"}, 0.05, 10.0));
}

TEST(Integrators, Gear5FromAMovingStartIsSecondOrder) {
  // φ = 0.3: x'''(0) = A ω³ sin φ ≠ 0, r3 = 0 is wrong by Δt³ x'''(0)/6 and the
  // velocity stays off by Δt² x'''(0)/12: second order, for both c0.
  const Case g316{"gear5", "", 0.5, 0.3}, g320{"gear5", ", c0: 0.15", 0.5, 0.3};
  const double p316 = order(g316, 0.05), p320 = order(g320, 0.05);
  std::printf("gear5 from a moving start: c0 = 3/16 %.3f, c0 = 3/20 %.3f\n", p316, p320);
  EXPECT_NEAR(p316, 2.0, 0.2);
  EXPECT_NEAR(p320, 2.0, 0.2);
  // Its size: the velocity offset δv turns into an oscillation of amplitude δv/ω.
  const double dt = 0.025, dv = dt * dt * 0.5 * std::sin(0.3) / 12.0;
  EXPECT_LT(error_at(g320, dt, 10.0), 1.1 * dv);
}

TEST(Integrators, VelocityVerletStableBelowOmegaDtTwoUnstableAbove) {
  double amp = 0;
  // ω Δt = 1.9: bounded, the numerical orbit stays within A / sqrt(1 - (ωΔt/2)²) = 3.2 A.
  error_at({"velocity_verlet"}, 1.9, 1.9 * 2000, &amp);
  EXPECT_LT(amp, 3.3 * kA);
  // ω Δt = 2.1: the amplification factor is 1.88 per step; after 100 steps > 1e20.
  error_at({"velocity_verlet"}, 2.1, 2.1 * 100, &amp);
  EXPECT_GT(amp, 1e20 * kA);
}

TEST(Integrators, Gear5StabilityLimitIsMeasuredNotAssumed) {
  // The limit is expected near ω Δt ≈ 0.3 for c0 = 3/16 (docs/physics.md "Gear
  // predictor–corrector, fifth order"); bracket it.
  double amp = 0;
  const Case g{"gear5"};
  error_at(g, 0.1, 0.1 * 5000, &amp);
  EXPECT_LT(amp, 1.01 * kA) << "stable (and slightly dissipative) at ω Δt = 0.1";
  error_at(g, 1.0, 1.0 * 2000, &amp);
  EXPECT_GT(amp, 100 * kA) << "unstable at ω Δt = 1";
  // Bisect the limit: unstable means the amplitude grew past 2 A within 4000 steps.
  double lo = 0.1, hi = 1.0;
  for (int k = 0; k < 10; ++k) {
    const double mid = 0.5 * (lo + hi);
    error_at(g, mid, mid * 4000, &amp);
    (amp > 2 * kA ? hi : lo) = mid;
  }
  std::printf("gear5 (c0 = 3/16) stability limit on the oscillator: omega dt = %.3f\n", lo);
  EXPECT_GT(lo, 0.2);
  EXPECT_LT(lo, 0.9);
}

// ---------------------------------------------------------------- leapfrog

TEST(Integrators, LeapfrogIsSecondOrder) {
  // With the half first kick the positions are those of velocity Verlet.
  const double p = order({"leapfrog"}, 0.1);
  std::printf("leapfrog measured order: %.3f\n", p);
  EXPECT_NEAR(p, 2.0, 0.2);
  const double e = error_at({"leapfrog"}, 0.05, 10.0), ev = error_at({"velocity_verlet"}, 0.05, 10.0);
  EXPECT_NEAR(e, ev, 1e-6 * ev);
}

TEST(Integrators, LeapfrogStableBelowOmegaDtTwoUnstableAbove) {
  // The positions obey Verlet's recurrence x_{n+1} - 2c x_n + x_{n-1} = 0 with
  // c = 1 - (ωΔt)²/2, which keeps x_n² - 2c x_n x_{n-1} + x_{n-1}² fixed. Started
  // at rest at x = A (x_1 = c A) that is A² (1 - c²), an ellipse on which |x| ≤ A:
  // for ω Δt < 2 (|c| < 1) the orbit is bounded by A itself.
  double amp = 0;
  error_at({"leapfrog"}, 1.99, 1.99 * 5000, &amp);
  EXPECT_LT(amp, (1 + 1e-9) * kA) << "bounded at omega dt = 1.99";
  // ω Δt = 2.01: the roots of λ² - 2cλ + 1 are real, |λ1| = |c| + sqrt(c² - 1) =
  // 1.2213, and from rest x_n = A (λ1^n + λ2^n) / 2 (the start splits A evenly).
  // A small amplitude keeps the spring within its linear range for 80 steps.
  const double A = 1e-9, c = 1 - 2.01 * 2.01 / 2, l1 = std::fabs(c) + std::sqrt(c * c - 1);
  error_at({"leapfrog", "", A}, 2.01, 2.01 * 80, &amp);
  std::printf("leapfrog at omega dt = 2.01: growth over 80 steps %.4g, predicted %.4g\n", amp / A,
              0.5 * std::pow(l1, 80));
  EXPECT_NEAR(amp / A, 0.5 * std::pow(l1, 80), 0.01 * 0.5 * std::pow(l1, 80));
}

TEST(Integrators, LeapfrogStateVelocityIsHalfAStepBehind) {
  // After a step to t the state holds v(t - Δt/2) = (x(t) - x(t - Δt)) / Δt, which
  // is velocity Verlet's synchronous v(t) less a(t) Δt/2; the positions are Verlet's.
  const double dt = 0.1;
  auto lf = build(oscillator("leapfrog", dt)), vv = build(oscillator("velocity_verlet", dt));
  auto &P = lf.world().particles, &Q = vv.world().particles;
  P.x[1] = P.x0[1] + kA;
  Q.x[1] = Q.x0[1] + kA;
  for (int s = 0; s < 200; ++s) {
    const double before = P.x[1];
    lf.sim->step();
    vv.sim->step();
    ASSERT_NEAR(P.vx[1], (P.x[1] - before) / dt, 1e-13) << "step " << s + 1;
    ASSERT_NEAR(P.x[1], Q.x[1], 1e-15) << "step " << s + 1;
    ASSERT_NEAR(P.vx[1], Q.vx[1] - 0.5 * dt * Q.fx[1] / Q.mass[1], 1e-15) << "step " << s + 1;
  }
}

TEST(Integrators, LeapfrogReportedEnergyOscillatesAtFirstOrder) {
  // The kernel's kinetic energy is ½ m v² of the state, here v(t - Δt/2) (as in
  // YADE). Against E0 the sum of kinetic and potential energy then swings by
  // ωΔt/2 · E0, first order in Δt, where Verlet's synchronous velocities stay
  // within (ωΔt)²/4 (docs/physics.md).
  for (double dt : {0.1, 0.05}) {
    double dev[2] = {0, 0};
    const char* names[2] = {"leapfrog", "velocity_verlet"};
    for (int k = 0; k < 2; ++k) {
      auto b = build(oscillator(names[k], dt));
      auto& P = b.world().particles;
      P.x[1] = P.x0[1] + kA;
      const double e0 = 0.5 * kA * kA;
      for (int s = 0; s < std::lround(20.0 / dt); ++s) {
        b.sim->step();
        const double e = b.sim->kinetic_energy() + b.sim->potential_energy();
        dev[k] = std::max(dev[k], std::fabs(e / e0 - 1));
      }
    }
    std::printf("dt %.2f: largest |E/E0 - 1| leapfrog %.4g, velocity_verlet %.4g\n", dt, dev[0], dev[1]);
    EXPECT_NEAR(dev[0], 0.5 * dt, 0.01 * 0.5 * dt);
    EXPECT_LT(dev[1], 0.3 * dt * dt);
  }
}

TEST(Integrators, LeapfrogIsBitIdenticalForOneAndTwoThreads) {
  // 6000 particles: above fracdem::kParallelGrain, so the loops run on the team.
  const std::string scene = fracdem::test::lattice(100, 60) +
                            "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}}}]\n"
                            "integrator: {type: leapfrog, dt: 0.2}\n"
                            "loading:\n"
                            "  - {type: velocity, group: {x_below: 0.75}, v: [-0.01, 0], dofs: x}\n"
                            "  - {type: velocity, group: {x_above: 98.75}, v: [0.01, 0], dofs: x}\n"
                            "damping: {type: viscous, gamma: 0.01}\n"
                            "stop: {max_steps: 1}\n";
  std::vector<double> state[2];
  std::size_t broken[2];
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    auto b = build(scene);
    for (int s = 0; s < 400; ++s) b.sim->step();
    const auto& P = b.world().particles;
    for (const auto* c : {&P.x, &P.y, &P.vx, &P.vy, &P.fx, &P.fy}) state[threads - 1].insert(state[threads - 1].end(), c->begin(), c->end());
    broken[threads - 1] = b.world().broken_count();
  }
  omp_set_num_threads(1);
  EXPECT_GT(broken[0], 0u) << "the comparison needs breaks";
  EXPECT_EQ(broken[0], broken[1]);
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}
