#pragma once
// Highest natural frequency of the scene at its current state, measured, not
// estimated from formulas: power iteration on the linearised force field.
// Every law counts (springs, beams with their rotations, Hertz and polygon
// contacts at the current overlap, walls), with no per-law code: K u is the
// force difference of a small displacement ε u, and the Rayleigh quotient
// λ = (u·K u)/(u·M u) converges to ω_max² from below.
//
// Used for the critical time step (Δt_c = limit / ω_max, the limit ωΔt of the
// integrator, 2 for Verlet) and for the guard messages. docs/physics.md
// "Critical time step".

#include <cstddef>
#include <functional>

#include "fracdem/world.hpp"

namespace fracdem {

struct ModeEstimate {
  double omega_max = 0;      // rad/s; 0 when nothing is stiff (loose particles) or all is prescribed
  std::size_t particle = 0;  // largest (mass-weighted) amplitude of the mode: where it lives
  bool rotation = false;     // that amplitude is the particle's rotation
  double x = 0, y = 0;       // the particle's position when measured
  int iterations = 0;
};

// forces() must evaluate the forces of the current positions into the state
// (Simulation::compute_forces). Positions, rotations and forces are restored on
// return. Only free components (inverse mass or inertia ≠ 0) move. The start
// vector comes from the counter-based generator keyed on `seed`, so the estimate
// is the same on every run and thread count.
ModeEstimate estimate_highest_frequency(World& w, const std::function<void()>& forces, int iterations,
                                        std::uint64_t seed);

}  // namespace fracdem
