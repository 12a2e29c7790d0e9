// Energy and momenta of an undamped, unloaded Timoshenko beam lattice under
// velocity Verlet (docs/physics.md "Timoshenko beam", "Velocity Verlet"). The
// beam forces are minus the gradient of the beam energy, so the lattice is a
// Hamiltonian system and the symplectic scheme keeps the total energy within a
// bounded band of width O(Δt²): no drift, and halving Δt shrinks the band by 4.
// Bond forces are antisymmetric and every beam's moments balance its shear
// couple, so linear and angular momentum are kept to round-off.
//
// The bound on the energy error: velocity Verlet conserves, mode by mode, the
// shadow energy ½ v² + ½ ω² x² (1 − (ωΔt)²/4) of a harmonic mode ω. The true
// energy then oscillates between the shadow energy and (1 − (ωΔt)²/4)⁻¹ times
// it, so the relative error of the total never exceeds (ω_max Δt)²/4 (to leading
// order, for small amplitudes). ω_max is measured by power iteration on the
// stiffness of the lattice at rest.

#include <cmath>
#include <random>

#include "harness.hpp"

using fracdem::test::build;

namespace {

constexpr int kSide = 12;
constexpr double kE = 1.0, kWidth = 0.3;

std::string beam_lattice(double dt) {
  return "fracdem: 1\nseed: 9\n"
         "model: {type: square_lattice, nx: " + std::to_string(kSide) + ", ny: " + std::to_string(kSide) +
         ", spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: timoshenko_beam, E: " + std::to_string(kE) + ", width: " + std::to_string(kWidth) + "}]\n"
         "integrator: {type: velocity_verlet, dt: " + std::to_string(dt) + "}\n"
         "stop: {max_steps: 1}\n";
}

// Random velocities and angular velocities, the same for every call.
void kick(fracdem::ParticleState& P) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t p = 0; p < P.n; ++p) {
    P.vx[p] = 0.05 * u(rng);
    P.vy[p] = 0.05 * u(rng);
    P.omega[p] = 0.1 * u(rng);
  }
}

struct Momenta {
  double px, py, L;        // Σ m v, Σ (I ω + m (x v_y − y v_x))
  double scale_p, scale_L; // sums of the magnitudes of the terms: the round-off scale
};

Momenta momenta(const fracdem::ParticleState& P) {
  Momenta m{0, 0, 0, 0, 0};
  for (std::size_t p = 0; p < P.n; ++p) {
    m.px += P.mass[p] * P.vx[p];
    m.py += P.mass[p] * P.vy[p];
    const double spin = P.inertia[p] * P.omega[p];
    const double orbit = P.mass[p] * (P.x[p] * P.vy[p] - P.y[p] * P.vx[p]);
    m.L += spin + orbit;
    m.scale_p += P.mass[p] * (std::fabs(P.vx[p]) + std::fabs(P.vy[p]));
    m.scale_L += std::fabs(spin) + P.mass[p] * (std::fabs(P.x[p] * P.vy[p]) + std::fabs(P.y[p] * P.vx[p]));
  }
  return m;
}

struct RunResult {
  double max_rel_energy_error;
  double final_rel_energy_error;
  double drift;  // mean energy of the last tenth of the run minus that of the first tenth, over E0
  double max_dp, max_dL;  // largest change of momentum and angular momentum, relative to their scales
  double e0;
};

RunResult run(double dt, long steps) {
  auto b = build(beam_lattice(dt));
  auto& sim = *b.sim;
  auto& P = b.world().particles;
  kick(P);
  sim.prepare();
  const double e0 = sim.kinetic_energy() + sim.potential_energy();
  const Momenta m0 = momenta(P);
  RunResult r{0, 0, 0, 0, 0, e0};
  double first = 0, last = 0;
  const long tenth = steps / 10;
  for (long s = 0; s < steps; ++s) {
    sim.step();
    const double e = sim.kinetic_energy() + sim.potential_energy();
    if (s < tenth) first += e;
    if (s >= steps - tenth) last += e;
    r.max_rel_energy_error = std::max(r.max_rel_energy_error, std::fabs(e - e0) / e0);
    r.final_rel_energy_error = std::fabs(e - e0) / e0;
    if (s % 16 == 15 || s + 1 == steps) {
      const Momenta m = momenta(P);
      r.max_dp = std::max({r.max_dp, std::fabs(m.px - m0.px) / m0.scale_p, std::fabs(m.py - m0.py) / m0.scale_p});
      r.max_dL = std::max(r.max_dL, std::fabs(m.L - m0.L) / m0.scale_L);
    }
  }
  r.drift = (last - first) / tenth / e0;
  return r;
}

// Largest eigenfrequency of the lattice at rest: power iteration on M^{-1/2} K M^{-1/2},
// with K v from central differences of the forces (x, y and θ of every node).
double omega_max() {
  auto b = build(beam_lattice(0.1));
  auto& P = b.world().particles;
  const std::size_t n = P.n;
  std::vector<double> v(3 * n), kv(3 * n);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& c : v) c = u(rng);
  auto scaled = [&](std::size_t k) { return k < 2 * n ? 1.0 / std::sqrt(P.mass[k % n]) : 1.0 / std::sqrt(P.inertia[k - 2 * n]); };
  const double h = 1e-6;
  double lambda = 0;
  for (int it = 0; it < 3000; ++it) {
    double norm = 0;
    for (double c : v) norm += c * c;
    norm = std::sqrt(norm);
    for (auto& c : v) c /= norm;
    auto displace = [&](double s) {
      for (std::size_t p = 0; p < n; ++p) {
        P.x[p] = P.x0[p] + s * h * scaled(p) * v[p];
        P.y[p] = P.y0[p] + s * h * scaled(n + p) * v[n + p];
        P.theta[p] = P.theta0[p] + s * h * scaled(2 * n + p) * v[2 * n + p];
      }
      b.sim->compute_forces();
    };
    displace(+1);
    for (std::size_t p = 0; p < n; ++p) kv[p] = P.fx[p], kv[n + p] = P.fy[p], kv[2 * n + p] = P.torque[p];
    displace(-1);
    for (std::size_t p = 0; p < n; ++p) {
      kv[p] = -(kv[p] - P.fx[p]) / (2 * h) * scaled(p);
      kv[n + p] = -(kv[n + p] - P.fy[p]) / (2 * h) * scaled(n + p);
      kv[2 * n + p] = -(kv[2 * n + p] - P.torque[p]) / (2 * h) * scaled(2 * n + p);
    }
    lambda = 0;
    for (std::size_t k = 0; k < 3 * n; ++k) lambda += v[k] * kv[k];
    v.swap(kv);
  }
  return std::sqrt(lambda);
}

}  // namespace

TEST(BeamEnergy, VerletKeepsEnergyBoundedAtSecondOrderAndMomentaToRoundOff) {
  const double w = omega_max();
  // Sanity: the axial chain limit 2 √(E h / m) = 1.095 is a lower bound on ω_max.
  ASSERT_GT(w, 1.0);
  ASSERT_LT(w, 3.0);
  const double dt = 0.1;
  const auto coarse = run(dt, 10000);
  const auto fine = run(dt / 2, 20000);  // the same simulated time, 1000
  const double bound = 0.25 * (w * dt) * (w * dt);
  const double ratio = coarse.max_rel_energy_error / fine.max_rel_energy_error;
  std::printf("omega_max = %.4f, omega_max dt = %.3f; E0 = %.6g\n", w, w * dt, coarse.e0);
  std::printf("dt = %.3f: max |dE|/E = %.3e (bound (omega_max dt)^2/4 = %.3e), final %.3e, drift %.1e, "
              "momentum %.1e, angular momentum %.1e\n",
              dt, coarse.max_rel_energy_error, bound, coarse.final_rel_energy_error, coarse.drift, coarse.max_dp,
              coarse.max_dL);
  std::printf("dt = %.3f: max |dE|/E = %.3e, final %.3e, drift %.1e, momentum %.1e, angular momentum %.1e; "
              "ratio %.3f\n",
              dt / 2, fine.max_rel_energy_error, fine.final_rel_energy_error, fine.drift, fine.max_dp, fine.max_dL,
              ratio);

  EXPECT_LT(coarse.max_rel_energy_error, bound);
  EXPECT_LT(fine.max_rel_energy_error, bound / 4);
  EXPECT_GT(coarse.max_rel_energy_error, 0.0);
  // Second order: the band shrinks by 2² when Δt is halved.
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
  // No drift: the mean energy of the last tenth of the run is that of the first tenth, to
  // well within the band (a first-order or non-symplectic scheme drifts by more than the band).
  EXPECT_LT(std::fabs(coarse.drift), 0.25 * coarse.max_rel_energy_error);
  EXPECT_LT(std::fabs(fine.drift), 0.25 * fine.max_rel_energy_error);
  for (const auto* r : {&coarse, &fine}) {
    EXPECT_LT(r->max_dp, 1e-12);
    EXPECT_LT(r->max_dL, 1e-12);
  }
}
