#include "stop_conditions.hpp"

#include <algorithm>
#include <cstdio>

namespace fracdem {

StopConditions::StopConditions(const Scene& scene, const World& world, const Measurement& measure,
                               const HealthChecks& health, const ForceEvaluator& forces, const PluginSet& plugins)
    : world_(world), measure_(measure), health_(health), forces_(forces) {
  const Params& s = scene.stop;
  if (s.has("max_steps")) max_steps_ = s.integer("max_steps");
  if (s.has("max_time")) max_time_ = s.number("max_time");
  in_two_ = s.boolean("broken_in_two");
  check_every_ = s.integer("check_every");
  if (forces_.tracks_residual()) residual_tol_ = s.number("residual_force");
  for (auto* l : plugins.loadings) steady_from_ = std::max(steady_from_, l->steady_from());
}

std::string StopConditions::limit_reached() const {
  if (max_steps_ >= 0 && world_.step >= max_steps_) return "max_steps reached";
  // Half a step of slack: the clock is a sum of steps and carries their rounding.
  if (max_time_ > 0 && world_.time >= max_time_ - 0.5 * world_.dt) return "max_time reached";
  return "";
}

void StopConditions::after_step() const {
  if (world_.step % kFiniteEvery == 0) health_.check_state();
}

void StopConditions::final_check() const {
  if (world_.step % kFiniteEvery != 0) health_.check_state();
}

bool StopConditions::broken_in_two_after_step() {
  if (!in_two_ || world_.broken_count() == state.breaks_seen || world_.step < state.next_check) return false;
  state.breaks_seen = world_.broken_count();
  state.next_check = world_.step + check_every_;
  return measure_.broken_in_two();
}

std::string StopConditions::equilibrium() const {
  if (!forces_.tracks_residual() || !(forces_.residual() <= residual_tol_) || world_.time < steady_from_) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "static equilibrium (residual force %.3g <= %.3g)", forces_.residual(), residual_tol_);
  return buf;
}

}  // namespace fracdem
