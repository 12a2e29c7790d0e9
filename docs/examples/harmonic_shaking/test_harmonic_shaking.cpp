// Tests of the harmonic shaking with the installed test kit: the prescribed
// motion itself, the steady response of a damped mass on a spring against the
// analytic amplitude, threads, restart and its reference case.
#include <cmath>
#include <numbers>
#include <string>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

constexpr double kA = 0.01;

// A fibre of mass 1 on a spring k = 1 (ω0 = 1) whose other end is shaken along
// the spring at the angular frequency w, with viscous damping γ.
std::string shaken_oscillator(double w, double gamma, double dt) {
  return ft::lattice_scene(2, 1, "bonds: [{type: central_spring, k: 1.0}]\n"
                                 "integrator: {type: velocity_verlet, dt: " + ft::num(dt) + "}\n"
                                 "damping: {type: viscous, gamma: " + ft::num(gamma) + "}\n"
                                 "loading: [{type: harmonic_shaking, group: {x_below: 0.5}, amplitude: [" +
                                 ft::num(kA) + ", 0], frequency: " + ft::num(w / (2 * std::numbers::pi)) + "}]\n");
}

}  // namespace

// The shaken end is where the loading puts it, at every step, to rounding.
TEST(HarmonicShaking, PrescribesPositionAndVelocity) {
  const double w = 0.5;
  fracdem::Session s = ft::prepared(shaken_oscillator(w, 0.0, 0.01));
  for (int n = 1; n <= 500; ++n) {
    s.step();
    const double t = s.time();
    EXPECT_NEAR(s.particle_column("x")[0], kA * std::sin(w * t), 1e-15) << "step " << n;
    EXPECT_NEAR(s.particle_column("vx")[0], kA * w * std::cos(w * t), 1e-15) << "step " << n;
    EXPECT_EQ(s.particle_column("y")[0], 0.0);
  }
}

// m x'' = −k (x − u) − γ m x' with u = A sin ωt settles at
// |X| = A / √((1 − r²)² + (2 ζ r)²), r = ω/ω0, ζ = γ/(2 ω0). After t = 150 the
// transient has decayed by e^(−ζ ω0 t) = 3e-7. Velocity Verlet evaluates the
// damping with the velocity half a step old, which adds γ Δt/2 to the mass:
// at Δt = 1e-3 that moves the amplitude by 3e-5 (at Δt = 0.01 by 3.3e-4, as
// measured); the largest sampled displacement over two periods is the
// amplitude to (ω Δt)²/8. Tolerance 1e-4.
TEST(HarmonicShaking, DrivesADampedOscillatorToTheAnalyticAmplitude) {
  const double w = 0.5, gamma = 0.2, zeta = gamma / 2, r = w;
  fracdem::Session s = ft::prepared(shaken_oscillator(w, gamma, 1e-3));
  s.step(150000);
  double amplitude = 0;
  for (int n = 0; n < 2 * 12567; ++n) {
    s.step();
    amplitude = std::max(amplitude, std::abs(s.particle_column("x")[1] - 1.0));
  }
  const double expected = kA / std::sqrt((1 - r * r) * (1 - r * r) + (2 * zeta * r) * (2 * zeta * r));
  EXPECT_NEAR(amplitude, expected, 1e-4 * expected);
}

namespace {
// A 8 x 4 spring lattice standing on a shaken bottom row, damped.
const std::string kTable = ft::lattice_scene(8, 4, R"(bonds: [{type: central_spring, k: 1.0}]
integrator: {type: velocity_verlet, dt: 0.05}
damping: {type: viscous, gamma: 0.05}
loading: [{type: harmonic_shaking, group: {y_below: 0.25}, amplitude: [0.05, 0.02], frequency: 0.2, phase: 0.3}]
output: [{type: csv, every: 10}]
)");
}  // namespace

TEST(HarmonicShaking, SameOnOneAndTwoThreads) { ft::expect_thread_independent(kTable, 200); }
TEST(HarmonicShaking, RestartFromACheckpointIsSeamless) { ft::expect_restart_identical(kTable, 200, 90); }

FRACDEM_REFERENCE_CASES(HarmonicShakingReference, FRACDEM_TEST_SOURCE_DIR "/reference");
