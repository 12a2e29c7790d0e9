#pragma once
// FIRE 2.0 (Bitzek et al., PRL 97, 170201, 2006; Guénolé et al., Comput.
// Mater. Sci. 173, 109584, 2020): the relaxation of a quasi-static load step
// as a minimisation (docs/physics.md "Relaxation by FIRE"). The scene's
// integrator (velocity Verlet) makes the moves; after each step the velocities
// are mixed towards the force direction while the power P = F·v is positive,
// with a time step that grows by f_inc after n_delay such steps up to dt_max;
// an uphill step (P <= 0) shrinks the time step by f_dec, moves back half a
// step and stops the particles. Translations and rotations are mixed each
// with their own norms (they have different units); P sums both.

#include <cstdint>

#include "fracdem/schema.hpp"
#include "fracdem/world.hpp"

namespace fracdem {

struct FireParams {
  double dt_max = 10, dt_min = 0.02;  // times the integrator's Δt
  std::int64_t n_delay = 20;
  double f_inc = 1.1, f_dec = 0.5, alpha_start = 0.25, f_alpha = 0.99;
  double dt_cap = 0;  // an absolute bound on the time step (1/ω_max); 0: none
  static FireParams from(const Params& quasi_static);
};

// The minimiser's memory within one load step (checkpointed).
struct FireState {
  double dt = 0, alpha = 0;
  std::int64_t positive = 0;  // consecutive steps with P > 0
  std::int64_t steps = 0;     // steps of this minimisation
  double peak_force = 0;      // the largest bond force seen so far in the run (the force scale's floor)
};

// quasi_static.relaxation is fire (absent: damped).
bool relaxes_by_fire(const Params& quasi_static);

// A new minimisation from the integrator's time step dt0.
void fire_start(FireState& s, const FireParams& p, double dt0);
// After a step of the integrator at time step s.dt (forces and velocities at
// the step's end): mixes or stops the velocities and sets the next time step.
void fire_after_step(World& w, FireState& s, const FireParams& p, double dt0);

}  // namespace fracdem
