// Elastic constants of the triangular spring lattice (docs/physics.md "Elastic
// constants of the triangular lattice"): Poisson ratio 1/3 and plane modulus
// E_2D = 2k/√3, within 2 %.
// The lattice is stretched by a ramped displacement of its end columns (x only,
// so the ends may contract) and relaxed with viscous damping to rest; strains
// are measured in the interior, away from the non-affine boundary layer.

#include <cmath>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::slope;
using fracdem::test::lattice;

namespace {


}  // namespace

TEST(LatticeElasticity, PoissonRatioOneThirdAndModulusTwoKOverRootThree) {
  const int nx = 40, ny = 24;
  const double k = 2.0, eps = 1e-4, L = nx - 0.5;
  auto b = build(lattice(nx, ny, k) +
                 "integrator: {type: velocity_verlet, dt: 0.2}\n"
                 "loading:\n"
                 "  - {type: displacement, group: {x_below: 0.25}, u: [0, 0], ramp_time: 1, dofs: x}\n"
                 "  - {type: displacement, group: {x_above: " + std::to_string(nx - 1.0 - 0.25) + "}, u: [" +
                 std::to_string(eps * L) + ", 0], ramp_time: 200, dofs: x}\n"
                 "damping: {type: viscous, gamma: 0.05}\n"
                 "stop: {max_steps: 1}\n");
  auto& sim = *b.sim;
  auto& P = b.world().particles;
  sim.prepare();
  double ke = 1;
  int steps = 0;
  // Relax until the kinetic energy is 1e-14 of the stored energy (k ε² s² per bond ~ 1e-8).
  for (; steps < 200000 && (steps < 2000 || ke > 1e-14 * sim.potential_energy()); ++steps) {
    sim.step();
    if (steps % 100 == 0) ke = sim.kinetic_energy();
  }
  ASSERT_LT(ke, 1e-14 * sim.potential_energy()) << "did not relax in " << steps << " steps";

  std::vector<double> xs, ux, ys, uy;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (P.x0[p] < 0.25 * L || P.x0[p] > 0.75 * L) continue;  // interior half
    xs.push_back(P.x0[p]);
    ux.push_back(P.x[p] - P.x0[p]);
    ys.push_back(P.y0[p]);
    uy.push_back(P.y[p] - P.y0[p]);
  }
  const double exx = slope(xs, ux), eyy = slope(ys, uy);
  const auto obs = sim.observe();
  const double nu = -eyy / exx;
  const double E = obs.get("stress") / exx;  // stress = reaction / (ny √3/2)
  RecordProperty("poisson_ratio", std::to_string(nu));
  RecordProperty("modulus_over_2k_root3", std::to_string(E / (2 * k / std::sqrt(3.0))));
  std::printf("relaxed in %d steps: nu = %.5f (1/3), E = %.5f (2k/sqrt3 = %.5f), exx = %.4g\n", steps, nu, E,
              2 * k / std::sqrt(3.0), exx);
  EXPECT_NEAR(nu, 1.0 / 3.0, 0.02 / 3.0) << "exx " << exx << " eyy " << eyy;
  EXPECT_NEAR(E, 2 * k / std::sqrt(3.0), 0.02 * 2 * k / std::sqrt(3.0));
  // The interior strain is the applied one up to the boundary layer at the grips.
  EXPECT_NEAR(exx, eps, 0.1 * eps);
}

TEST(LatticeElasticity, SquareSpringLatticeHasNoPoissonEffectAlongAnAxis) {
  // docs/physics.md "Central spring": nearest-neighbour springs only; pulled along x, y
  // does not contract.
  // The diagonals (their own bond family and law) are what would couple x and y.
  auto b = build(
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: 20, ny: 10, spacing: 1.0, density: 1.0, diagonals: true}\n"
      "bonds:\n"
      "  - {type: central_spring, k: 1.0, family: axis}\n"
      "  - {type: central_spring, k: 1.0e-9, family: diagonal}\n"  // present but negligible
      "integrator: {type: velocity_verlet, dt: 0.2}\n"
      "loading:\n"
      "  - {type: displacement, group: {x_below: 0.5}, u: [0, 0], ramp_time: 1, dofs: x}\n"
      "  - {type: displacement, group: {x_above: 18.5}, u: [0.0019, 0], ramp_time: 100, dofs: x}\n"
      "damping: {type: viscous, gamma: 0.1}\n"
      "stop: {max_steps: 1}\n");
  ASSERT_EQ(b.world().bonds.size(), 2u);
  EXPECT_EQ(b.world().bonds[0].size(), 19u * 10 + 20 * 9);  // axis bonds
  EXPECT_EQ(b.world().bonds[1].size(), 2u * 19 * 9);        // two diagonals per cell
  auto& sim = *b.sim;
  auto& P = b.world().particles;
  sim.prepare();
  for (int s = 0; s < 4000; ++s) sim.step();
  double worst_y = 0;
  for (std::size_t p = 0; p < P.n; ++p) worst_y = std::max(worst_y, std::fabs(P.y[p] - P.y0[p]));
  // Strain 1e-4 along x; the diagonals' coupling is 1e-9 of it.
  EXPECT_LT(worst_y, 1e-9);
  const auto obs = sim.observe();
  // Each of the 10 rows is a chain of springs k: σ = k ε (per row height 1).
  EXPECT_NEAR(obs.get("stress") / obs.get("strain"), 1.0, 0.01);
}
