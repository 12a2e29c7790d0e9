#pragma once
// Stage III of Wittel et al. Table 1: the forces and moments of the current state, from
// every bond law (with its gather), the contact law, the walls, gravity, the
// loadings that apply forces and the damping, in that order; and what is
// measured of them (the out-of-balance force, the stored energy).

#include <cstddef>
#include <string>
#include <vector>

#include "broad_phase.hpp"
#include "load_clock.hpp"
#include "plugin_set.hpp"
#include "stage.hpp"

namespace fracdem {

class ForceEvaluator {
 public:
  ForceEvaluator(const Scene& scene, World& world, PluginSet& plugins, const LoadClock& clock);

  void compute();
  // Inside a step, contact history advances with the step (walls too); a
  // force evaluation outside one (a probe, prepare) leaves it.
  void set_stepping(bool stepping) { stepping_ = stepping; }
  // --profile: time each contributor of the next evaluations.
  void set_timed(bool timed) { timed_ = timed; }
  std::vector<Stage>& parts() { return parts_; }
  const std::vector<Stage>& parts() const { return parts_; }
  std::string describe() const;  // the contributors, for the stage's line in --dry-run

  // Largest |force| or |moment| on a free component (damping excluded), from
  // the last evaluation; tracked only when stop.residual_force is set.
  bool tracks_residual() const { return track_residual_; }
  double residual() const { return residual_; }
  void set_residual(double r) { residual_ = r; }  // a restored checkpoint's
  double free_force_max() const;                   // of the current force arrays, damping included
  // Elastic energy stored in bonds, contacts and walls (observation steps only).
  double potential_energy() const;
  bool gravity() const { return gravity_; }

 private:
  const Scene& scene_;
  World& world_;
  PluginSet& plugins_;
  const LoadClock& clock_;
  bool gravity_ = false;
  Vec2 g_{0, 0};
  bool track_residual_ = false;
  bool damped_ = false;  // the scene's damping acts (not under FIRE relaxation)
  double residual_ = 0;
  bool stepping_ = false;
  bool timed_ = false;
  std::vector<Stage> parts_;  // stage III by contributor (--profile)
};

}  // namespace fracdem
