// Tests of symplectic Euler with the installed test kit: a harmonic oscillator
// against the scheme's own recurrence and frequency, threads, restart and its
// reference case.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

// A fibre of mass m ≈ 1 on a spring k = 1 to a clamped one (ω = √(k/m)), started at 0.01.
std::string oscillator(double dt) {
  return ft::lattice_scene(2, 1, "bonds: [{type: central_spring, k: 1.0}]\n"
                                 "integrator: {type: symplectic_euler, dt: " + std::to_string(dt) + "}\n"
                                 "loading:\n"
                                 "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}\n"
                                 "  - {type: initial_velocity, group: {x_above: 0.5}, v: [0.01, 0]}\n");
}

// The free fibre's displacements after 0, 1, ..., steps steps; `omega2` gets k/m.
std::vector<double> displacements(double dt, int steps, double& omega2) {
  fracdem::Session s = ft::prepared(oscillator(dt));
  omega2 = 1.0 / s.particle_column("mass")[1];
  std::vector<double> u{s.particle_column("x")[1] - 1.0};
  for (int n = 0; n < steps; ++n) {
    s.step();
    u.push_back(s.particle_column("x")[1] - 1.0);
  }
  return u;
}

}  // namespace

// x_{n+1} − 2 x_n + x_{n−1} = −(ω Δt)² x_n, to rounding (the spring is linear in
// the displacement along its axis).
TEST(SymplecticEuler, FollowsTheStormerRecurrence) {
  const double dt = 0.2;
  double omega2 = 0;
  const auto u = displacements(dt, 400, omega2);
  for (std::size_t n = 1; n + 1 < u.size(); ++n)
    EXPECT_NEAR(u[n + 1] - 2 * u[n] + u[n - 1], -omega2 * dt * dt * u[n], 1e-14) << "step " << n;
}

// Ten periods, from the upward zero crossings: 2π / ω̃ with ω̃ = (2/Δt) asin(ω Δt/2),
// 1.05 % shorter than the exact 2π/ω at ω Δt = 0.5, and measured to 1e-4.
TEST(SymplecticEuler, OscillatesAtTheModifiedFrequency) {
  const double dt = 0.5;
  double omega2 = 0;
  const auto u = displacements(dt, 200, omega2);
  const double w = std::sqrt(omega2);
  std::vector<double> up;  // times of the upward zero crossings, linearly interpolated
  for (std::size_t n = 0; n + 1 < u.size(); ++n)
    if (u[n] < 0 && u[n + 1] >= 0) up.push_back(dt * (n + u[n] / (u[n] - u[n + 1])));
  ASSERT_GE(up.size(), 11u);
  const double period = (up[10] - up[0]) / 10;
  const double expected = 2 * std::numbers::pi / (2 / dt * std::asin(w * dt / 2));
  EXPECT_NEAR(period, expected, 1e-4 * expected);
  EXPECT_LT(period, 2 * std::numbers::pi / w * 0.99);
}

namespace {
// A shaken, damped beam lattice: forces, torques and rotations all integrated.
const std::string kBeams =
    "fracdem: 1\n"
    "model: {type: square_lattice, nx: 6, ny: 4, spacing: 1.0, density: 1.0}\n"
    "bonds: [{type: timoshenko_beam, E: 100.0, width: 0.3}]\n"
    "integrator: {type: symplectic_euler, dt: 0.005}\n"
    "damping: {type: viscous, gamma: 0.2}\n"
    "loading: [{type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}]\n"
    "output: [{type: csv, every: 10}]\n"
    "stop: {max_steps: 100}\n";
ft::CheckOptions shaken() {
  ft::CheckOptions o;
  o.perturb = {.seed = 3, .position = 0.01, .rotation = 0.02, .velocity = 0.05};
  return o;
}
}  // namespace

TEST(SymplecticEuler, SameOnOneAndTwoThreads) { ft::expect_thread_independent(kBeams, 100, shaken()); }
TEST(SymplecticEuler, RestartFromACheckpointIsSeamless) { ft::expect_restart_identical(kBeams, 100, 40, shaken()); }

FRACDEM_REFERENCE_CASES(SymplecticEulerReference, FRACDEM_TEST_SOURCE_DIR "/reference");
