// Integrators on a harmonic oscillator (PHYSICS.md §3): measured convergence
// order, and the stability limit ω Δt = 2 of velocity Verlet.
// The oscillator: particle 1 (mass 1) on a spring k = 1 to particle 0, which a
// velocity loading clamps, so ω = 1 and x(t) = l0 + A cos t exactly.

#include <cmath>

#include "harness.hpp"

using fracdem::test::build;

namespace {

constexpr double kA = 0.01;  // small amplitude: the spring is linear along its axis

std::string oscillator(const std::string& integrator, double dt, const std::string& extra = "") {
  // radius 0.1, density 1/(π 0.01): mass exactly 1 up to rounding in the density text.
  return "fracdem: 1\n"
         "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: 1.0, radius: 0.1, density: 31.830988618379067}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n"
         "integrator: {type: " + integrator + ", dt: " + std::to_string(dt) + extra + "}\n"
         "loading: [{type: velocity, group: {x_below: 0.5}, v: [0, 0]}]\n"
         "stop: {max_steps: 1}\n";
}

// Error in x at time T against the exact solution, and the largest |x - l0| seen.
double error_at(const std::string& integrator, double dt, double T, double* amplitude = nullptr,
                const std::string& extra = "") {
  auto b = build(oscillator(integrator, dt, extra));
  auto& P = b.world().particles;
  const double m = P.mass[1];
  const double omega = std::sqrt(1.0 / m);
  P.x[1] = P.x0[1] + kA;
  const long steps = std::lround(T / dt);
  double amp = 0;
  for (long s = 0; s < steps; ++s) {
    b.sim->step();
    amp = std::max(amp, std::fabs(P.x[1] - P.x0[1]));
    if (!std::isfinite(amp)) break;
  }
  if (amplitude) *amplitude = amp;
  return std::fabs(P.x[1] - P.x0[1] - kA * std::cos(omega * steps * dt));
}

double order(const std::string& integrator, double dt, const std::string& extra = "") {
  const double T = 10.0;
  const double e1 = error_at(integrator, dt, T, nullptr, extra), e2 = error_at(integrator, dt / 2, T, nullptr, extra);
  return std::log2(e1 / e2);
}

}  // namespace

TEST(Integrators, VelocityVerletIsSecondOrder) {
  const double p = order("velocity_verlet", 0.1);
  EXPECT_NEAR(p, 2.0, 0.1);
  // The error is Verlet's phase error: the numerical frequency is ω (1 + (ωΔt)²/24),
  // so at T the position is off by A |sin ωT| ωT (ωΔt)²/24 (5.67e-4 A at ωΔt = 0.05, T = 10).
  const double predicted = kA * std::fabs(std::sin(10.0)) * 10.0 * 0.05 * 0.05 / 24.0;
  EXPECT_NEAR(error_at("velocity_verlet", 0.05, 10.0), predicted, 0.02 * predicted);
}

TEST(Integrators, Gear5IsHigherOrderOnASmoothProblem) {
  // Default c0 = 3/16 and the position-only value 3/20 (Allen & Tildesley).
  const double p316 = order("gear5", 0.1);
  const double p320 = order("gear5", 0.1, ", c0: 0.15");
  std::printf("measured order on the oscillator: gear5 c0=3/16 %.2f, c0=3/20 %.2f\n", p316, p320);
  // Measured 4.7 and 4.1 between ωΔt = 0.1 and 0.05; Verlet's is 2.
  EXPECT_GT(p316, 3.5) << "c0 = 3/16";
  EXPECT_GT(p320, 3.5) << "c0 = 3/20";
  // At the same step Gear5 beats Verlet on this smooth problem.
  EXPECT_LT(error_at("gear5", 0.05, 10.0, nullptr, ", c0: 0.15"), error_at("velocity_verlet", 0.05, 10.0));
}

TEST(Integrators, VelocityVerletStableBelowOmegaDtTwoUnstableAbove) {
  double amp = 0;
  // ω Δt = 1.9: bounded, the numerical orbit stays within A / sqrt(1 - (ωΔt/2)²) = 3.2 A.
  error_at("velocity_verlet", 1.9, 1.9 * 2000, &amp);
  EXPECT_LT(amp, 3.3 * kA);
  // ω Δt = 2.1: the amplification factor is 1.88 per step; after 100 steps > 1e20.
  error_at("velocity_verlet", 2.1, 2.1 * 100, &amp);
  EXPECT_GT(amp, 1e20 * kA);
}

TEST(Integrators, Gear5StabilityLimitIsMeasuredNotAssumed) {
  // PHYSICS.md §3.2 expects the limit near ω Δt ≈ 0.3 for c0 = 3/16; bracket it.
  double amp = 0;
  error_at("gear5", 0.1, 0.1 * 5000, &amp);
  EXPECT_LT(amp, 1.01 * kA) << "stable (and slightly dissipative) at ω Δt = 0.1";
  error_at("gear5", 1.0, 1.0 * 2000, &amp);
  EXPECT_GT(amp, 100 * kA) << "unstable at ω Δt = 1";
  // Bisect the limit: unstable means the amplitude grew past 2 A within 4000 steps.
  double lo = 0.1, hi = 1.0;
  for (int k = 0; k < 10; ++k) {
    const double mid = 0.5 * (lo + hi);
    error_at("gear5", mid, mid * 4000, &amp);
    (amp > 2 * kA ? hi : lo) = mid;
  }
  std::printf("gear5 (c0 = 3/16) stability limit on the oscillator: omega dt = %.3f\n", lo);
  EXPECT_GT(lo, 0.2);
  EXPECT_LT(lo, 0.9);
}
