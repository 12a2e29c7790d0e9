#pragma once
// The step pipeline of Wittel et al. Table 1, derived from what the scene's plugins
// declare: II predictor, II.4 boundary conditions (loadings that prescribe
// motion), II.5 neighbours (a contact law), III forces, IV corrector, V bond
// history (laws with history), V bond energies (a plugin needs them), V
// fracture criterion (fracture laws), and the
// stages the drivers run between steps, VI updates and VII observe. One list:
// step() runs the stages that have a body, --dry-run prints all of them,
// --profile times all of them.
//
// Step rejection (Integrator::rejects_steps): the state at the start of a step
// is kept, and a step the integrator refuses after its corrector is redone
// from it with a smaller Δt.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "broad_phase.hpp"
#include "forces.hpp"
#include "load_clock.hpp"
#include "plugin_set.hpp"
#include "stage.hpp"

namespace fracdem {

class Pipeline {
 public:
  // after_boundary: what follows the loadings' boundary conditions (the
  // quasi-static driver holds the prescribed components at rest); may be empty.
  // bond_energies: a plugin needs BondTable::energy (stage "V bond energies" before the fracture criterion).
  Pipeline(const Scene& scene, World& world, PluginSet& plugins, ForceEvaluator& forces, BroadPhase* broad_phase,
           const LoadClock& clock, std::function<void()> after_boundary, bool bond_energies);

  void step(bool timed);  // timed: add each stage's wall time to Stage::seconds
  // Stage VI.2: refreshes the contact candidates if the skin or a break asks for it.
  void update_neighbors(bool force);
  std::size_t check_fracture();       // stage V alone; the number of new breaks
  std::size_t commit_bond_history();  // stage "V bond history" alone; the bonds it ended
  void evaluate_bond_energies();      // stage "V bond energies" alone
  void apply_boundary_conditions();   // stage II.4 alone (prepare)
  // The specimen's strain on the breaks recorded since the last stamp (done by
  // step() and check_fracture(); a driver that breaks a bond itself calls it).
  void stamp_breaks();
  // The Δt of the next step (FIRE relaxation); the clock's origin moves with it.
  void set_dt(double dt);
  // Minimising relaxation (FIRE) commits what is irreversible only at
  // equilibrium: while suspended, step() skips stages V bond history and V
  // fracture criterion (commit_bond_history() and check_fracture() still run them).
  void suspend_irreversible(bool suspended) { irreversible_suspended_ = suspended; }
  // The specimen's strain, stamped on each break at the end of its step (BreakEvent::strain).
  void set_break_strain(std::function<double()> f) { break_strain_ = std::move(f); }

  const std::vector<Stage>& stages() const { return stages_; }
  // The stages the drivers run between steps, for their --profile time.
  Stage& updates() { return stages_[updates_]; }
  Stage& observe() { return stages_[observe_]; }
  std::int64_t rejected_steps() const { return rejected_; }
  void set_rejected_steps(std::int64_t n) { rejected_ = n; }  // a restored checkpoint's

 private:
  void save_step_start();
  void restore_step_start();
  void advance_clock();

  World& world_;
  PluginSet& plugins_;
  ForceEvaluator& forces_;
  BroadPhase* broad_phase_;
  const LoadClock& clock_;
  std::function<void()> after_boundary_;
  std::function<double()> break_strain_;
  std::vector<Stage> stages_;
  std::size_t corrector_ = 0, updates_ = 0, observe_ = 0;
  // Stages V bond history and V fracture criterion, if the scene has them.
  std::size_t history_ = static_cast<std::size_t>(-1), fracture_ = static_cast<std::size_t>(-1);
  bool force_neighbors_ = false, irreversible_suspended_ = false;
  std::int64_t rejected_ = 0;
  // The state at the start of the step, for an integrator that may reject it.
  struct StepStart {
    std::vector<double> x, y, vx, vy, theta, omega, slip;
    std::vector<std::uint32_t> ci, cj;
    double time = 0, time_origin = 0;
    std::int64_t step = 0, step_origin = 0;
  } start_;
};

}  // namespace fracdem
