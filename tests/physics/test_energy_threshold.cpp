// Energy criterion (plugins/fracture/energy_threshold, docs/physics.md
// "Energy criterion"): U_b ≥ U_max with the bond law's own energy per element.
//   - Central spring: U = ½ k Δl², so it breaks at Δl_c = √(2 U_max / k); with
//     k = 2 and U_max = 0.25, Δl_c = 0.5 exactly (exactly representable: the
//     boundary is hit in floating point), and 1e-9 less does not break.
//   - Timoshenko beam: the per-bond energies sum to the law's energy() (1e-12
//     relative: the same terms summed in another order), and each is
//     U = ½ (N Δl − M_i φ_i − M_j φ_j) (Clapeyron, exact for the law's linear
//     form in its corotational coordinates; 1e-10 relative: Δl = ε l0 rounds).
//   - A beam loaded in pure bending breaks by energy, which no strain rule sees.
//   - The cause is the law's own ("energy"), declared in init: breaks.csv
//     names it; a bond law that gives no energies is refused at build.

#include <cmath>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::build_error;

namespace {

std::string two_particles(const std::string& bond, const std::string& fracture) {
  return "fracdem: 1\n"
         "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
         "bonds: [" + bond + "]\n"
         "fracture: [" + fracture + "]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n";
}

// Stretches the spring by dl and runs the fracture check with energies filled
// as stage V does; returns the number of breaks.
std::size_t stretch_spring(double dl) {
  auto b = build(two_particles("{type: central_spring, k: 2.0}", "{type: energy_threshold, energy_max: 0.25}"));
  auto& P = b.world().particles;
  P.x[1] = P.x0[1] + dl;
  b.sim->compute_forces();
  b.sim->evaluate_bond_energies();
  return b.sim->check_fracture();
}

}  // namespace

TEST(EnergyThreshold, SpringBreaksAtTheAnalyticElongation) {
  EXPECT_EQ(stretch_spring(0.5), 1u);
  EXPECT_EQ(stretch_spring(0.5 * (1 - 1e-9)), 0u);
  EXPECT_EQ(stretch_spring(-0.5), 1u);  // the energy does not know the sign: compression too
}

TEST(EnergyThreshold, BeamEnergiesSumToTheLawAndObeyClapeyron) {
  auto b = build(
      "fracdem: 1\nseed: 5\n"
      "model: {type: triangular_lattice, nx: 6, ny: 4, spacing: 1.0, fibre_fraction: 0.5, density: 1.0}\n"
      "bonds: [{type: timoshenko_beam, E: 10.0, width: 0.2}]\n"
      "fracture: [{type: energy_threshold, energy_max: 1.0e6}]\n"
      "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  for (std::size_t p = 0; p < P.n; ++p) {  // a small, smooth deformation with rotations
    P.x[p] += 1e-4 * std::sin(1.3 * P.y0[p] + 0.2 * p);
    P.y[p] += 1e-4 * std::cos(0.7 * P.x0[p]);
    P.theta[p] += 2e-4 * std::sin(0.9 * P.x0[p] + P.y0[p]);
  }
  b.sim->compute_forces();
  b.sim->evaluate_bond_energies();
  const auto& t = b.world().bonds[0];
  double sum = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    sum += t.energy[k];
    const double dl = t.strain[k] * t.rest_length[k];
    // ti, tj are the moments on the ends (restoring: opposite to φ).
    const double clapeyron = 0.5 * (t.axial_force[k] * dl - t.ti[k] * t.phi_i[k] - t.tj[k] * t.phi_j[k]);
    EXPECT_NEAR(t.energy[k] / clapeyron, 1.0, 1e-10) << "bond " << k;
  }
  EXPECT_NEAR(sum / b.sim->potential_energy(), 1.0, 1e-12);
}

TEST(EnergyThreshold, PureBendingBreaksByEnergyAndNamesItsCause) {
  // Both ends turned by φ the same way: no strain, no chord rotation, U = (k_d + k_o) φ².
  auto b = build(two_particles("{type: timoshenko_beam, E: 1.0, width: 0.1}", "{type: energy_threshold, energy_max: 1e-6}"));
  auto& P = b.world().particles;
  P.theta[0] = P.theta[1] = 0.05;
  b.sim->compute_forces();
  EXPECT_DOUBLE_EQ(b.world().bonds[0].strain[0], 0.0);
  b.sim->evaluate_bond_energies();
  ASSERT_EQ(b.sim->check_fracture(), 1u);
  const auto& w = b.world();
  EXPECT_EQ(w.break_causes.name(w.breaks.at(0).cause), "energy");
  EXPECT_GE(static_cast<int>(w.breaks.at(0).cause), 10);  // a declared cause, past the shipped ones
}

TEST(EnergyThreshold, ABondLawWithoutEnergiesIsRefused) {
  const std::string e = build_error(
      "fracdem: 1\n"
      "model: {type: hpfrcc, nx: 6, ny: 3, spacing: 1.0, density: 1.0, fiber_width: 0.1,\n"
      "        fibers: [{from: [1.5, 1.0], to: [4.5, 1.0], inclination: 0}]}\n"
      "bonds:\n"
      "  - {type: timoshenko_beam, family: matrix, E: 40.0, b_over_a: 2}\n"
      "  - {type: fiber_pullout, family: fiber, E: 200.0, cell_size: 1.0, debond_strain: 0.02, force_ratio: 0.5, hook_slip: 0.1}\n"
      "fracture: [{type: energy_threshold, energy_max: 1.0}]\n"
      "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  EXPECT_NE(e.find("bonds[1]: bond law 'fiber_pullout' gives no energy per bond, but fracture[0] (energy_threshold) "
                   "needs bond energies"),
            std::string::npos)
      << e;
}
