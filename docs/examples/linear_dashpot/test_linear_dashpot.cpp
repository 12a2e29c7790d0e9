// Tests of the linear spring–dashpot contact with the installed test kit: a
// head-on impact of two disks against the analytic oscillator (maximum overlap,
// coefficient of restitution), threads, restart and its reference case.
#include <cmath>
#include <numbers>
#include <string>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

constexpr double kKn = 1000.0;

// Two disks of radius 0.45 (mass π 0.45², density 1) 0.1 apart, thrown at each other at ±0.5.
std::string impact(double zeta) {
  return "fracdem: 1\n"
         "model: {type: random_disks, nx: 2, ny: 1, spacing: 1.0, r_min: 0.45, r_max: 0.45, density: 1.0, jitter: 0}\n"
         "contacts: [{type: linear_dashpot, k_n: 1000.0, zeta: " + std::to_string(zeta) + "}]\n"
         "integrator: {type: velocity_verlet, dt: 1.0e-4}\n"
         "loading:\n"
         "  - {type: initial_velocity, group: {x_below: 1.0}, v: [0.5, 0]}\n"
         "  - {type: initial_velocity, group: {x_above: 1.0}, v: [-0.5, 0]}\n"
         "stop: {max_steps: 4000}\n";
}

struct Impact {
  double max_overlap = 0, rebound = 0, meff = 0;
};

// Steps through the impact until the disks are apart again.
Impact collide(double zeta) {
  fracdem::Session s = ft::prepared(impact(zeta));
  const auto m = s.particle_column("mass");
  Impact out;
  out.meff = m[0] * m[1] / (m[0] + m[1]);
  bool touched = false;
  for (int n = 0; n < 4000; ++n) {
    s.step();
    const auto x = s.particle_column("x");
    const double overlap = 0.9 - (x[1] - x[0]);
    out.max_overlap = std::max(out.max_overlap, overlap);
    if (overlap > 0) touched = true;
    if (touched && overlap < -0.01) break;
  }
  const auto vx = s.particle_column("vx");
  out.rebound = (vx[1] - vx[0]) / 1.0;  // over the approach speed |v_j − v_i| = 1
  return out;
}

// The clamped linear dashpot: with β = ζ ω0 and ω = ω0 √(1 − ζ²) the overlap
// is δ = (v/ω) e^(−βt) sin ωt, but the force k δ + c δ̇ vanishes before δ does,
// at ω t_c = π − atan2(2 β ω, ω0² − 2 β²); from there the disks fly apart at
// δ̇(t_c), so e = −e^(−β t_c) (cos ω t_c − (β/ω) sin ω t_c) (Schwager and
// Pöschel 2007), a little above the unclamped exp(−π ζ / √(1 − ζ²)).
double restitution(double zeta) {
  const double b = zeta, w = std::sqrt(1 - zeta * zeta);
  const double tc = (std::numbers::pi - std::atan2(2 * b * w, 1 - 2 * b * b)) / w;
  return -std::exp(-b * tc) * (std::cos(w * tc) - b / w * std::sin(w * tc));
}

}  // namespace

// Undamped: the rebound is elastic and the deepest overlap is v / ω0, ω0 = √(k_n / m_eff).
// The tolerance is the step's: the contact starts and ends between steps, ω0 Δt = 0.0056.
TEST(LinearDashpot, ElasticImpactReachesTheOscillatorAmplitude) {
  const Impact r = collide(0.0);
  EXPECT_NEAR(r.rebound, 1.0, 1e-3);
  EXPECT_NEAR(r.max_overlap, 1.0 / std::sqrt(kKn / r.meff), 1e-3 * r.max_overlap);
}

TEST(LinearDashpot, DampedImpactReboundsWithTheRestitutionOfZeta) {
  for (double zeta : {0.1, 0.3}) {
    const Impact r = collide(zeta);
    EXPECT_NEAR(r.rebound, restitution(zeta), 2e-3) << "zeta " << zeta;
    EXPECT_GT(r.rebound, std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)));  // the clamp's doing
  }
}

namespace {
// Twelve disks nearly touching, thrown about: contacts open and close within the steps.
const std::string kBox =
    "fracdem: 1\nseed: 5\n"
    "model: {type: random_disks, nx: 4, ny: 3, spacing: 1.0, r_min: 0.46, r_max: 0.5, density: 1.0}\n"
    "contacts: [{type: linear_dashpot, k_n: 1000.0, zeta: 0.2}]\n"
    "integrator: {type: velocity_verlet, dt: 1.0e-3}\n"
    "output: [{type: csv, every: 20}]\n"
    "stop: {max_steps: 200}\n";
ft::CheckOptions thrown() {
  ft::CheckOptions o;
  o.perturb = {.seed = 4, .position = 0.02, .velocity = 0.5};
  return o;
}
}  // namespace

TEST(LinearDashpot, SameOnOneAndTwoThreads) { ft::expect_thread_independent(kBox, 200, thrown()); }
TEST(LinearDashpot, RestartFromACheckpointIsSeamless) { ft::expect_restart_identical(kBox, 200, 90, thrown()); }

FRACDEM_REFERENCE_CASES(LinearDashpotReference, FRACDEM_TEST_SOURCE_DIR "/reference");
