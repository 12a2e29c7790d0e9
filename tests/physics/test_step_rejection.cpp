// Step rejection of adaptive gear5 through the kernel (Integrator::accept,
// Simulation::step): a disk in free flight (no force: the step grows to
// dt_max) hits a stiff Hertz wall, a jump of the stiffness from 0 to its contact
// value that no error estimate sees coming. With rejection the contact steps are
// redone at the step the tolerance asks for and the bounce returns the energy;
// accepted blindly, the first contact step overshoots and most of the energy is
// lost. (The 1- and 2-thread identity of adaptive runs, rejections included, is
// in test_adaptive_gear.cpp: its scene runs with the default reject: true.)

#include <cmath>

#include "harness.hpp"

using fracdem::test::build;

namespace {

std::string bounce(bool reject) {
  return std::string("fracdem: 1\n"
                     "model: {type: square_lattice, nx: 1, ny: 1, spacing: 1.0, radius: 0.5, density: 1.0}\n"
                     "walls: [{type: half_plane, point: [0, -1.0], normal: [0, 1], E: 1.0e4, nu: 0.3}]\n"
                     "integrator: {type: gear5, dt: 1e-3, tolerance: 1e-9, dt_min: 1e-9, dt_max: 0.05, reject: ") +
         (reject ? "true" : "false") +
         "}\n"
         "loading: [{type: initial_velocity, group: {all: true}, v: [0, -1]}]\n"
         "stop: {max_time: 1.2}\n";
}

struct Outcome {
  double energy_ratio, vy;
  std::int64_t rejected, steps;
};

Outcome run(bool reject) {
  auto b = build(bounce(reject));
  b.sim->prepare();
  const double e0 = b.sim->kinetic_energy();
  while (b.world().time < 1.18) b.sim->step();  // contact from t = 0.5 to about 0.58
  return {b.sim->kinetic_energy() / e0, b.world().particles.vy[0], b.sim->rejected_steps(),
          static_cast<std::int64_t>(b.world().step)};
}

}  // namespace

TEST(StepRejection, AStiffnessJumpIsRedoneAndTheBounceKeepsItsEnergy) {
  const Outcome with = run(true), without = run(false);
  std::printf("energy after the bounce / before: %.9f with rejection (%lld rejected of %lld steps), %.6f without\n",
              with.energy_ratio, static_cast<long long>(with.rejected), static_cast<long long>(with.steps),
              without.energy_ratio);
  EXPECT_GT(with.rejected, 0);
  EXPECT_NEAR(with.energy_ratio, 1.0, 1e-4);  // undamped Hertz: restitution 1
  EXPECT_NEAR(with.vy, 1.0, 1e-4);
  EXPECT_LT(without.energy_ratio, 0.9);  // the failure mode the rejection removes
  EXPECT_EQ(without.rejected, 0);
}
