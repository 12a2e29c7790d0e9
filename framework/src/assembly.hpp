#pragma once
// Stage I of Wittel et al. Table 1: the world and the plugins' set-up from a scene.

#include <cstddef>
#include <memory>

#include "broad_phase.hpp"
#include "plugin_set.hpp"
#include "scene.hpp"

namespace fracdem {

struct Assembly {
  bool rotations = false;          // rotational degrees of freedom integrated (a plugin needs them)
  std::size_t dropped_bonds = 0;   // generated bonds no law takes (a scene without bond laws)
  bool bond_energies = false;      // a plugin needs BondTable::energy (Needs::bond_energies)
  std::unique_ptr<BroadPhase> broad_phase;  // contact detection, for a scene with a contact law
};

// Generates the model, checks it, fills the bond tables and runs every
// plugin's init(). Throws BuildError located at the block at fault.
Assembly assemble(const Scene& scene, PluginSet& plugins, World& world);

}  // namespace fracdem
