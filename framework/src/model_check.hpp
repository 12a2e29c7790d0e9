#pragma once
// The built model checked before anything runs (docs/reliability.md): every
// derived quantity a step divides by or takes a root of (masses, inertias,
// radii, rest lengths) finite and positive, and no two particles at one
// place. A scene whose parameters make them otherwise (density 1e308, a
// spacing of 0, masses of 1e-320) is refused by `fracdem check` with what
// came out wrong, where, and the block and parameters it came from, instead
// of a run that blames the time step or writes NaN.

#include "fracdem/world.hpp"
#include "scene.hpp"

namespace fracdem {

// Each throws a BuildError located at the block that made the bad value.
// check_particles runs before the inverse masses are taken, check_bonds once
// the bonds are assigned; check_model is both.
void check_particles(const Scene& scene, const ParticleState& particles);
void check_bonds(const Scene& scene, const World& world);
void check_model(const Scene& scene, const World& world);

}  // namespace fracdem
