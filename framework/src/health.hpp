#pragma once
// The guards of a run: the time-step check at the start (the scene's highest
// natural frequency against the integrator's stability limit) and the state
// checks while it runs. Both drivers use the same checks.

#include <functional>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"
#include "scene.hpp"
#include "stability.hpp"

namespace fracdem {

class HealthChecks {
 public:
  HealthChecks(const Scene& scene, World& world, const Integrator& integrator);

  // Measures ω_max at the prepared initial state (compute_forces evaluates the
  // forces of the current positions) and fills warnings() when Δt is near or
  // past the stability limit (docs/physics.md "Critical time step").
  void check_time_step(const std::function<void()>& compute_forces);
  // Non-finite state, stop.max_kinetic_energy passed, or a particle moving more
  // than half its radius in a step: InstabilityError naming step and particle.
  void check_state() const;

  const ModeEstimate& mode() const { return mode_; }
  ModeEstimate& mode() { return mode_; }  // a restored checkpoint's
  double critical_dt() const;
  std::string describe_mode(const char* what) const;
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::vector<std::string>& warnings() { return warnings_; }

 private:
  const Scene& scene_;
  World& world_;
  const Integrator& integrator_;
  ModeEstimate mode_;
  std::vector<std::string> warnings_;
};

}  // namespace fracdem
