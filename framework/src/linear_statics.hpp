#pragma once
// Linear statics of the bonded lattice (docs/physics.md "One break at a time"):
// the stiffness of the intact bonds in the reference configuration, assembled
// from the bond laws (BondLaw::linear_stiffness), the prescribed displacements
// of the loadings, and the solution of K_ff u_f = −K_fp u_p by a sparse LDLᵀ
// factorisation (Eigen::SimplicialLDLT, fill-reducing AMD ordering).
//
// What makes K_ff singular is treated so that the solution stays the physical
// one: a fragment that no prescribed component holds (cut off by breaks, or a
// particle that hangs on no bond) carries no load and is left at rest, stress
// free, where it is (its mean displacement, no rotation); a dof of no stiffness
// or of a mechanism (a particle dangling on one spring, a hinge) is held at
// zero displacement, which the loads do not resist (they are orthogonal to
// K's null space), so the rest of the solution does not depend on it.

#include <cstdint>
#include <memory>
#include <vector>

#include "fracdem/world.hpp"
#include "plugin_set.hpp"

namespace fracdem {

class Simulation;

class LinearStatics {
 public:
  // Takes the dof layout (2 or 3 per particle), which dofs the loadings
  // prescribe (zero inverse mass or inertia) and the sparsity of every bond.
  LinearStatics(const World& w, const PluginSet& plugins);
  ~LinearStatics();

  int dofs_per_particle() const { return dpp_; }
  std::size_t free_dofs() const { return nfree_; }

  // The prescribed displacements of every dof (free ones 0) at load time t:
  // the loadings applied at t and read back, the state left as it was.
  std::vector<double> prescribed(World& w, const PluginSet& plugins, double t) const;

  struct Solution {
    std::vector<double> unit;  // u per unit load factor, every dof (prescribed ones included)
    std::vector<double> rest;  // displacement of the fragments left at rest (not scaled)
    std::size_t pinned = 0;    // dofs held at zero: no stiffness, or a mechanism
    std::size_t frozen = 0;    // dofs of fragments at rest
    double seconds = 0;        // assembly and solution
  };
  // The solution for the bonds intact now and the prescribed displacements
  // `up` (per unit load factor, from prescribed()); the fragments at rest keep
  // their current displacement in w.
  Solution solve(const World& w, const PluginSet& plugins, const std::vector<double>& up);

  // Puts the state at load factor λ: x = x0 + λ u + rest (θ likewise), every
  // velocity zero. The prescribed components get λ·up: the caller applies the
  // loadings at the matching load time before, which sets the same values.
  void set_state(World& w, const Solution& s, double lambda) const;

  // The linear strain and end rotations of bond b of table t under u:
  // ε = n·(u_j − u_i)/l0, φ = θ − t·(u_j − u_i)/l0 (0 for a law without rotations).
  void element_response(const World& w, const PluginSet& plugins, const std::vector<double>& u, std::uint32_t t,
                        std::uint32_t b, double& eps, double& phi_i, double& phi_j) const;

 private:
  struct Factor;
  int dpp_ = 2;
  std::size_t ndof_ = 0, nfree_ = 0;
  std::vector<std::int64_t> free_index_;  // per dof: its row in K_ff, −1 if prescribed
  std::unique_ptr<Factor> f_;
};

// The static equilibrium of the intact bonds at strain `strain`, by the linear
// solve above: the positions (x, y and θ per particle; θ empty without
// rotations) the quasi-static relaxation must converge to, for the tests of
// the relaxation methods. The simulation's state is not changed. Throws a
// BuildError when the scene cannot be treated exactly (the refusals of
// one_break) and needs a quasi_static block (its strain to load-time rate).
struct LinearPositions {
  std::vector<double> x, y, theta;
};
LinearPositions linear_equilibrium(Simulation& sim, double strain);

}  // namespace fracdem
