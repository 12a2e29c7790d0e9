#pragma once
// Replays of a reference case (tests/reference/reference_case.hpp): build the
// scene with the same loader and plugins a run uses, perturb it, step it, and
// record what the reference compares.

#include <string>
#include <vector>

#include "reference_case.hpp"

namespace fracdem::reference {

// Dynamics (bond, contact, wall, fracture, integrator, loading, damping and
// analysis cases): frame "step0" after prepare() (forces, torques, energies,
// per-bond and per-contact results, observables) and frame "after" c.steps
// steps later (the same plus positions, velocities, rotations and breaks).
// threads > 1 also lowers the parallel grain to 1, so the tiny system really
// splits across the team.
std::vector<Frame> replay_dynamics(const Case& c, int threads);

// The dynamics replay cut in two: steps/2 steps, a checkpoint (serialized and
// parsed back), a fresh build of the scene restored from it, the remaining
// steps; frame "after" only. Must equal the plain replay's bit for bit.
std::vector<Frame> replay_dynamics_restarted(const Case& c);

// Generators: frame "built", the particles and bond tables as generated.
std::vector<Frame> replay_generator(const Case& c, int threads);

// Outputs: run the scene to its end into a fresh folder and record frame
// "files", every number of every file written (CSV columns, VTK arrays, the
// .pvd time steps); text cells enter as a checksum.
std::vector<Frame> replay_output(const Case& c, int threads);

}  // namespace fracdem::reference
