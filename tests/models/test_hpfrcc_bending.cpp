// Three-point bending of a notched HPFRCC beam (issue 8, Wittel et al. Fig. 22): the
// load–deflection curve rises with the fibre content. A scaled-down
// scenes/hpfrcc_bending.yaml (30 × 8 cells of 1 mm, a 2 mm notch, span 25 mm,
// the same materials) is pushed to 1 mm of deflection for v_f = 0.05, 0.4 and
// 0.81, two realisations each; the initial stiffness (load at 0.1 mm / 0.1 mm)
// and the peak load, averaged over the realisations, must both increase with v_f.
// Averages over two seeds, as the issue asks: one realisation's peak depends on
// where the disorder lets the notch-tip cells break first. Measured (seeds 1, 2):
// stiffness 1.77, 2.78, 3.52 MN/m², peak 1.44, 2.53, 3.35 kN/m, so each step up in
// v_f raises the means by 25 % or more: far above the seed-to-seed spread
// (≤ 0.45 kN/m in the peak). The runs print their numbers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

namespace {

struct Curve {
  double stiffness = 0, peak = 0;
};

Curve bend(double vf, int seed) {
  const std::string text =
      "fracdem: 1\nseed: " + std::to_string(seed) + "\n"
      "model: {type: hpfrcc, nx: 30, ny: 8, spacing: 1.0e-3, disorder: 0.8, density: 5000,\n"
      "        notches: [{edge: bottom, at: 15.0e-3, depth: 2.0e-3, width: 1.0e-3}],\n"
      "        fiber_volume_fraction: " + num(vf) + ", fiber_length: 8.0e-3, fiber_width: 1.0e-4}\n"
      "bonds:\n"
      "  - {type: timoshenko_beam, family: matrix, E: 4.0e7, b_over_a: 2}\n"
      "  - {type: fiber_pullout, family: fiber, E: 2.1e8, cell_size: 1.0e-3, debond_strain: 0.02, force_ratio: 0.5, "
      "hook_slip: 0.1}\n"
      "fracture: [{type: strain_rotation, family: matrix, eps_max: 0.03, theta_max: 0.0523599}]\n"
      "contacts: [{type: polygon_overlap, E: 1.0e7, gamma_n: 1.0e5}]\n"
      "walls:\n"
      "  - {type: segment, a: [2.5e-3, -5.0e-3], b: [2.5e-3, 0], thickness: 2.0e-3, E: 1.0e7, nu: 0, gamma_n: 1.0e5, "
      "mu: 0.5, kt_ratio: 0.5}\n"
      "  - {type: segment, a: [27.5e-3, -5.0e-3], b: [27.5e-3, 0], thickness: 2.0e-3, E: 1.0e7, nu: 0, gamma_n: 1.0e5, "
      "mu: 0.5, kt_ratio: 0.5}\n"
      "  - {type: segment, a: [15.0e-3, 13.0e-3], b: [15.0e-3, 8.0e-3], thickness: 2.0e-3, E: 1.0e7, nu: 0, "
      "gamma_n: 1.0e5, velocity: [0, -0.05]}\n"
      "damping: {type: viscous, gamma: 200}\n"
      "integrator: {type: velocity_verlet, dt: 1.0e-6}\n"
      "stop: {max_time: 0.02}\n";
  auto b = build(text);
  b.sim->prepare();
  Curve c;
  const double v = 0.05;
  for (int s = 1; s <= 20000; ++s) {
    b.sim->step();
    const double load = b.sim->wall_force(2).y;  // the particles push the pin up
    c.peak = std::max(c.peak, load);
    if (s == 2000) c.stiffness = load / (v * b.world().time);
  }
  return c;
}

}  // namespace

TEST(HpfrccBending, LoadDeflectionRisesWithTheFibreContent) {
  const std::vector<double> contents = {0.05, 0.4, 0.81};
  std::vector<Curve> mean;
  for (double vf : contents) {
    Curve m;
    for (int seed : {1, 2}) {
      const Curve c = bend(vf, seed);
      std::printf("v_f %.3f seed %d: stiffness %.4g N/m/m, peak %.4g N/m\n", vf, seed, c.stiffness, c.peak);
      m.stiffness += 0.5 * c.stiffness, m.peak += 0.5 * c.peak;
    }
    mean.push_back(m);
  }
  for (std::size_t k = 1; k < mean.size(); ++k) {
    EXPECT_GT(mean[k].stiffness, mean[k - 1].stiffness) << "v_f " << contents[k];
    EXPECT_GT(mean[k].peak, mean[k - 1].peak) << "v_f " << contents[k];
  }
}
