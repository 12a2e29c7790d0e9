#pragma once
// Builds a World from a validated Scene and runs the step pipeline of seed
// Table 1 with exactly the stages the scene's plugins need.

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fracdem/errors.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/session.hpp"
#include "broad_phase.hpp"
#include "scene.hpp"
#include "stability.hpp"

namespace fracdem {

// The run's settings and result are the public API's (fracdem/session.hpp).
using RunOptions = RunSettings;

struct Stage {
  std::string name;    // Table 1 stage, e.g. "III forces"
  std::string detail;  // plugin and library behind it
  std::function<void()> run;
  double seconds = 0;
};

class ProgressLine;

class Simulation {
 public:
  Simulation(const Scene& scene, PluginCatalog& catalog);
  ~Simulation();

  World& world() { return world_; }
  const World& world() const { return world_; }
  const Scene& scene() const { return scene_; }

  // Applies boundary conditions at t = 0, evaluates the initial forces and
  // starts the integrator. run() and step() call it if nobody has.
  void prepare();
  bool prepared() const { return prepared_; }
  // The guards of a run on the current state (non-finite values, energy
  // blow-up, runaway): throws InstabilityError naming the step and the particle.
  void check_health() const { check_finite(); }
  void step();  // one pass through the pipeline
  void compute_forces();
  std::size_t check_fracture();  // stage V alone; returns the number of new breaks
  // The bond laws' history update of an accepted step (stage "V bond history"
  // alone); returns the bonds it ended (a fibre pulled out).
  std::size_t commit_bond_history();
  // Stage VI.2: refreshes the contact candidates if the skin or a break asks for it.
  void update_neighbors(bool force = false);
  const BroadPhase* broad_phase() const { return broad_phase_.get(); }
  Observables observe() const;
  double potential_energy() const;
  double kinetic_energy() const;
  Vec2 wall_force(std::size_t k) const { return walls_.at(k)->force(); }
  // Largest |force| or |moment| on a free component (damping excluded), from the
  // last force evaluation; tracked only when stop.residual_force is set.
  double residual_force() const { return residual_; }
  double free_force_max() const;  // of the current force arrays, damping included
  // True when no path of intact bonds joins the lowest and highest loading groups.
  bool broken_in_two() const;

  RunResult run(const RunOptions& opts);

  // The run recorder (run_recorder.cpp): the output folder with
  // scene.resolved.yaml and run.json ("running"), the outputs and the
  // analyses' own files opened, the schedule that says which output writes at
  // which step, and run.json's final word.
  void open_folder(const std::string& out_dir);
  void reset_output_schedule();  // nothing written yet (a run from the start)
  void open_outputs();
  // Writes the outputs due at this step (every one with force) and the
  // analyses' record of it; observes only then, or always with always_observe.
  // Returns the last observation.
  const Observables& record(bool force, bool always_observe);
  void close_outputs() noexcept;
  void finish_folder(const RunResult& result);
  const Observables& last_observation() const { return recorded_obs_; }

  // Checkpoint and restart (checkpoint.cpp, docs/reliability.md). checkpoint()
  // is the whole state between two steps; restore() puts it back into this
  // freshly built simulation of the same scene, after which run() continues
  // from that step, bit-identical to the run that wrote it. It refuses
  // (CheckpointError) a checkpoint of another kernel ABI, and one of other
  // plugin versions or of another scene (it lists what differs) unless
  // allow_changes; `stop` and `checkpoint` may always change.
  std::vector<CheckpointSection> checkpoint() const;
  void restore(const std::vector<CheckpointSection>& sections, const std::string& file, bool allow_changes);
  bool restarted() const { return restarted_; }

  // Highest natural frequency at the prepared initial state (power iteration,
  // stability.hpp) and the critical step limit / ω_max of the integrator.
  const ModeEstimate& highest_mode() const { return mode_; }
  double critical_dt() const;
  // What the user should hear before the run starts (time step near or past
  // the stability limit); filled by prepare().
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Steps the integrator rejected and redid with a smaller Δt.
  std::int64_t rejected_steps() const { return rejected_steps_; }

  // Quasi-static driver (quasi_static.cpp): true when the scene has a quasi_static block.
  bool quasi_static() const { return quasi_static_; }
  // The time the loadings and walls see: the clock in a dynamic run, the load
  // time of the current load step in a quasi-static one (frozen while relaxing).
  double load_clock() const { return quasi_static_ ? load_time_ : world_.time; }
  // The measured strain (cheap: no analyses).
  double current_strain() const;

  std::string describe_pipeline() const;  // what `--dry-run` prints
  const std::vector<Stage>& stages() const { return stages_; }
  const std::vector<std::string>& bond_law_names() const { return bond_names_; }
  std::string run_json(const RunResult* result, double wall, const std::string& status) const;

 private:
  bool output_due(std::size_t k, bool force) const;
  void step(bool timed);  // timed: add each stage's wall time to Stage::seconds
  // Quasi-static driver (quasi_static.cpp).
  struct QsSettings;
  void setup_quasi_static();
  void hold_prescribed();  // zero velocity of every prescribed component (held while relaxing)
  double strain_per_load_time();
  void affine_increment(double from_strain, double to_strain);
  bool relax(const RunOptions& opts, RunResult& result, ProgressLine& progress);
  // Writes a checkpoint into checkpoint_dir_ and removes the oldest beyond keep.
  void write_checkpoint();
  // The plugins in scene order with the prefix of their checkpoint sections.
  std::vector<std::pair<std::string, Plugin*>> checkpointed_plugins() const;
  std::string until_reached(const Observables& o);
  void run_quasi_static(const RunOptions& opts, RunResult& result, ProgressLine& progress,
                        const std::function<const Observables&(bool)>& record);
  void build_world();
  void build_pipeline();
  void check_finite() const;
  void check_time_step();
  void save_step_start();
  void restore_step_start();
  std::string describe_mode(const char* what) const;

  const Scene& scene_;
  PluginCatalog& catalog_;
  World world_;
  // Every plugin of the scene, in the family table's order (fracdem/families.hpp),
  // and typed views of them for the stages that call one family.
  struct Instance {
    const Block* block;
    const FamilyInfo* family;
    std::unique_ptr<Plugin> plugin;
  };
  std::vector<Instance> plugins_;
  Generator* generator_ = nullptr;
  std::vector<BondLaw*> bond_laws_;
  std::vector<std::string> bond_names_;
  std::vector<FractureLaw*> fracture_;
  Integrator* integrator_ = nullptr;
  std::vector<Loading*> loadings_;
  ForceField* damping_ = nullptr;
  ContactLaw* contact_ = nullptr;
  std::vector<Wall*> walls_;
  std::unique_ptr<BroadPhase> broad_phase_;
  std::vector<Analysis*> analyses_;
  std::vector<std::vector<std::string>> analysis_columns_;
  mutable std::vector<double> analysis_values_;
  int strain_loading_ = -1;  // a loading that imposes the strain (stretch), or -1
  // Quasi-static driver state.
  bool quasi_static_ = false;
  double load_time_ = 0;
  double load_time_per_step_ = 0;  // load time that raises the strain by strain_step
  std::int64_t load_step_ = 0, relax_steps_ = 0;
  bool relaxed_ = true;
  std::int64_t unrelaxed_steps_ = 0;  // load steps recorded before relaxing
  std::vector<std::vector<double>> until_history_;
  bool gravity_ = false;
  Vec2 g_{0, 0};
  std::vector<Output*> outputs_;
  // The run recorder's state (run_recorder.cpp).
  std::string out_dir_;
  Observables recorded_obs_;
  std::unique_ptr<OutputContext> output_context_;  // while a folder is open
  std::size_t outputs_opened_ = 0, analyses_opened_ = 0;
  std::vector<Stage> stages_;
  Stage updates_stage_, observe_stage_;  // run-loop work, timed for --profile
  std::vector<Stage> force_parts_;        // stage III by contributor (--profile)
  bool time_force_parts_ = false;
  int lo_load_ = -1, hi_load_ = -1;  // loading groups that measure strain and stress
  int axis_ = 0;
  double gauge_length_ = 0;
  bool prepared_ = false;
  bool stepping_ = false;  // inside step(): force evaluations advance contact history
  bool track_residual_ = false;
  std::size_t dropped_bonds_ = 0;
  double residual_ = 0;
  std::size_t breaks_seen_ = 0;
  ModeEstimate mode_;
  std::vector<std::string> warnings_;
  // Step rejection (Integrator::rejects_steps): the state at the start of the step.
  struct StepStart {
    std::vector<double> x, y, vx, vy, theta, omega, slip;
    std::vector<std::uint32_t> ci, cj;
    double time = 0;
    std::int64_t step = 0;
  } step_start_;
  std::size_t corrector_stage_ = 0;
  bool force_neighbors_ = false;
  std::int64_t rejected_steps_ = 0;
  // Run-loop bookkeeping, members so that a checkpoint carries it: the step
  // each output last wrote, the step the analyses last recorded, the next
  // broken-in-two check, and the relaxation under way in a quasi-static run.
  std::vector<std::int64_t> written_;
  std::int64_t recorded_ = -1, next_check_ = 0;
  bool in_relax_ = false;
  std::size_t relax_breaks_ = 0;
  std::int64_t relax_since_break_ = 0;
  bool restarted_ = false;
  std::string restart_file_;  // for run.json
  std::int64_t restart_step_ = 0;
  std::string checkpoint_dir_;  // empty: no checkpoints (no output folder)
  std::int64_t checkpoint_every_ = 0, checkpoint_keep_ = 2, last_checkpoint_ = -1;
  mutable std::vector<std::uint32_t> uf_parent_;  // scratch of broken_in_two()
  mutable std::vector<std::uint8_t> uf_mark_;
};

}  // namespace fracdem
