#include "stop_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fracdem/plugin.hpp"
#include "quasi_static.hpp"

namespace fracdem {

StopConditions::StopConditions(const Scene& scene, const World& world, const Measurement& measure,
                               const HealthChecks& health, const ForceEvaluator& forces, const PluginSet& plugins)
    : scene_(scene), world_(world), measure_(measure), health_(health), forces_(forces) {
  const Params& s = scene.stop;
  if (s.has("max_steps")) max_steps_ = s.integer("max_steps");
  if (s.has("max_time")) max_time_ = s.number("max_time");
  in_two_ = s.boolean("broken_in_two");
  check_every_ = s.integer("check_every");
  // The residual is also tracked for FIRE relaxation; only stop.residual_force stops on it.
  if (s.has("residual_force")) residual_tol_ = s.number("residual_force");
  for (auto* l : plugins.loadings) steady_from_ = std::max(steady_from_, l->steady_from());
}

LimitProgress StopConditions::progress(std::int64_t load_step, const Observables* last) const {
  LimitProgress p;
  auto add = [&p](double f) { p.done.push_back(std::clamp(std::isfinite(f) ? f : 0.0, 0.0, 1.0)); };
  if (max_steps_ > 0) add(static_cast<double>(world_.step) / static_cast<double>(max_steps_));
  if (max_time_ > 0) add(world_.time / max_time_);
  p.may_stop_sooner = in_two_ || residual_tol_ > 0;
  if (load_step >= 0 && scene_.quasi_static) {
    const Params& q = *scene_.quasi_static;
    // The applied strain counts load steps, exactly; the measured one lags behind it while cracks open.
    // one_break has no strain step: the measured strain of its last event.
    if (!steps_by_one_break(q))
      add(q.number("strain_step") * static_cast<double>(load_step) / q.number("max_strain"));
    else if (const double* e = last ? last->find("strain") : nullptr)
      add(std::fabs(*e) / q.number("max_strain"));
    for (const Params& u : q.list("until")) {
      const double* v = last ? last->find(u.string("observable")) : nullptr;
      if (u.has("at_least") && v && u.number("at_least") > 0) add(*v / u.number("at_least"));
      else p.may_stop_sooner = true;  // unchanged_for, or an at_least not yet observed
    }
  }
  return p;
}

double eta_seconds(double elapsed, const LimitProgress& first, const LimitProgress& now) {
  double left = -1;
  for (std::size_t k = 0; k < now.done.size() && k < first.done.size(); ++k) {
    const double gained = now.done[k] - first.done[k];
    if (!(gained > 0) || !(elapsed > 0)) continue;
    const double t = elapsed * (1.0 - now.done[k]) / gained;
    left = left < 0 ? t : std::min(left, t);
  }
  return left;
}

std::string exit_reason(int status, const std::string& why) {
  if (status == 1) return "interrupted";
  if (status == 2) return "failed";
  auto starts = [&why](const char* s) { return why.rfind(s, 0) == 0; };
  if (starts("max_steps")) return "max_steps";
  if (starts("max_time")) return "max_time";
  if (starts("max_strain")) return "max_strain";
  if (starts("broken in two")) return "broken_in_two";
  if (starts("static equilibrium")) return "residual_force";
  if (starts("stopped by the watcher")) return "watcher";
  if (starts("closed by the program")) return "closed";
  if (why.find("(until:") != std::string::npos || why.find("(unchanged for") != std::string::npos) return "until";
  return "completed";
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
  if (!(residual_tol_ > 0) || !(forces_.residual() <= residual_tol_) || world_.time < steady_from_) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "static equilibrium (residual force %.3g <= %.3g)", forces_.residual(), residual_tol_);
  return buf;
}

}  // namespace fracdem
