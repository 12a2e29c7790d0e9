#pragma once
// The stop conditions of the scene's `stop` block and the guards on the state,
// as objects both drivers share (the dynamic run loop checks them around every
// step; the quasi-static driver around every relaxation step and after every
// load step): max_steps, max_time, an interrupt, broken_in_two, the residual
// force of static equilibrium, and the state checks every 16 steps.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "forces.hpp"
#include "health.hpp"
#include "measurement.hpp"

namespace fracdem {

struct Observables;

// How far a run is toward each limit of its scene that can be measured, as
// fractions done in [0, 1]: max_steps, max_time and, in a quasi-static run,
// max_strain and every until ... at_least. A condition without such a measure
// (broken_in_two, residual_force, until ... unchanged_for) may stop it sooner.
struct LimitProgress {
  std::vector<double> done;
  bool may_stop_sooner = false;
};

// Seconds left to the nearest limit at the pace between a first sample and
// now, `elapsed` seconds apart: for each limit elapsed (1 - f) / (f - f0), the
// least of them; -1 when no limit has advanced (no estimate).
double eta_seconds(double elapsed, const LimitProgress& first, const LimitProgress& now);

// What ended a run, as one word for run.json's "exit_reason": the stop
// condition (max_steps, max_time, max_strain, until, broken_in_two,
// residual_force), "watcher", "closed", "interrupted" or "failed".
std::string exit_reason(int status, const std::string& stop_reason);  // status: RunStatus as int

class StopConditions {
 public:
  StopConditions(const Scene& scene, const World& world, const Measurement& measure, const HealthChecks& health,
                 const ForceEvaluator& forces, const PluginSet& plugins);

  // Before a step: "max_steps reached", "max_time reached", or "".
  std::string limit_reached() const;
  static bool interrupted(const std::atomic<bool>* flag) { return flag && flag->load(); }
  // After a step: the state's guards every 16 steps (throws InstabilityError).
  void after_step() const;
  // At the end: the guards once more, unless the last step had them.
  void final_check() const;

  // The fractions done (see LimitProgress); load_step < 0 in a dynamic run, `last`
  // the last observation (for until ... at_least), or nullptr.
  LimitProgress progress(std::int64_t load_step, const Observables* last) const;

  bool stops_when_broken_in_two() const { return in_two_; }
  // Dynamic runs: after a step with a new break, at most every check_every
  // steps, whether the specimen is broken in two.
  bool broken_in_two_after_step();
  // Dynamic runs: "static equilibrium (...)" once the residual force is at most
  // stop.residual_force after every loading is steady; "" otherwise.
  std::string equilibrium() const;

  // What the broken_in_two check remembers between steps (checkpointed).
  struct State {
    std::size_t breaks_seen = 0;
    std::int64_t next_check = 0;
  } state;

  static constexpr std::int64_t kFiniteEvery = 16;

 private:
  const Scene& scene_;
  const World& world_;
  const Measurement& measure_;
  const HealthChecks& health_;
  const ForceEvaluator& forces_;
  std::int64_t max_steps_ = -1;
  double max_time_ = -1;
  bool in_two_ = false;
  std::int64_t check_every_ = 100;
  double residual_tol_ = 0;
  double steady_from_ = 0;  // the time from which every loading is steady
};

}  // namespace fracdem
