#pragma once
// A scene built and ready to run: the kernel's parts put together. Each part
// has one job and its own file (docs/architecture.md "The kernel's parts"):
//   plugin_set      every plugin of the scene, in the family table's order
//   assembly        stage I: the world and the plugins' set-up
//   forces          stage III and what is measured of it (residual, energy)
//   pipeline        the stages of a step (Wittel et al. Table 1), step rejection
//   measurement     the observables registry, strain, stress, connectivity
//   health          the time-step check and the state guards
//   stop_conditions the scene's stop block, shared by both drivers
//   dynamic_driver, quasi_static   the two ways a run advances
//   run_recorder    output folder and schedule, run.json, checkpoint schedule
//   checkpoint      the whole state to and from checkpoint sections
//   dry_run         the --dry-run text and run.json
// The public face of all this is fracdem::Session (fracdem/session.hpp).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "assembly.hpp"
#include "forces.hpp"
#include "fracdem/errors.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/session.hpp"
#include "health.hpp"
#include "load_clock.hpp"
#include "measurement.hpp"
#include "pipeline.hpp"
#include "plugin_set.hpp"
#include "quasi_static.hpp"
#include "run_recorder.hpp"
#include "scene.hpp"
#include "stop_conditions.hpp"

namespace fracdem {

// The run's settings and result are the public API's (fracdem/session.hpp).
using RunOptions = RunSettings;

class ProgressLine;
class RunLog;
class OneBreakDriver;
struct LinearPositions;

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
  void step() {
    prepare();
    pipeline_.step(false);
  }
  void compute_forces() { forces_.compute(); }
  std::size_t check_fracture() { return pipeline_.check_fracture(); }
  std::size_t commit_bond_history() { return pipeline_.commit_bond_history(); }
  void evaluate_bond_energies() { pipeline_.evaluate_bond_energies(); }  // stage "V bond energies" alone
  void update_neighbors(bool force = false) { pipeline_.update_neighbors(force); }
  const BroadPhase* broad_phase() const { return assembly_.broad_phase.get(); }
  Observables observe() const { return measure_.observe(); }
  double potential_energy() const { return forces_.potential_energy(); }
  double kinetic_energy() const { return measure_.kinetic_energy(); }
  Vec2 wall_force(std::size_t k) const { return plugins_.walls.at(k)->force(); }
  double residual_force() const { return forces_.residual(); }
  double free_force_max() const { return forces_.free_force_max(); }
  bool broken_in_two() const { return measure_.broken_in_two(); }
  // The guards of a run on the current state: throws InstabilityError naming the step and the particle.
  void check_health() const { health_.check_state(); }

  RunResult run(const RunOptions& opts);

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

  const ModeEstimate& highest_mode() const { return health_.mode(); }
  double critical_dt() const { return health_.critical_dt(); }
  const std::vector<std::string>& warnings() const { return health_.warnings(); }
  std::int64_t rejected_steps() const { return pipeline_.rejected_steps(); }

  bool quasi_static() const { return qs_ != nullptr; }
  double load_clock() const { return clock_.now(); }
  double current_strain() const { return measure_.strain(); }
  std::int64_t load_step() const;
  // An analysis added by the program driving the session, before prepare()
  // (Session::add_analysis); its columns follow the scene's.
  void add_analysis(std::unique_ptr<Analysis> a);
  // The state was changed from outside between two steps (Session::set_velocities,
  // move_group): the neighbours and forces of the new state, and the
  // integrator's history started over from it, as prepare() does.
  void state_changed();
  World& mutable_world() { return world_; }  // the quasi-static driver's; 0 in a dynamic run

  std::string describe_pipeline() const;  // what `--dry-run` prints (dry_run.cpp)
  const std::vector<Stage>& stages() const { return pipeline_.stages(); }
  const std::vector<std::string>& bond_law_names() const { return plugins_.bond_names; }
  const PluginSet& plugins() const { return plugins_; }  // the plugin objects (tests of their optional virtuals)
  std::string run_json(const RunResult* result, double wall, const std::string& status) const;

  // The run recorder, for a Session stepped by hand (run_recorder.hpp).
  void open_folder(const std::string& out_dir) {
    recorder_.open_folder(out_dir, restarted_, run_json(nullptr, 0, "running"));
  }
  void reset_output_schedule() { recorder_.reset_schedule(); }
  void open_outputs() { recorder_.open_outputs(); }
  const Observables& record(bool force, bool always_observe) { return recorder_.record(force, always_observe); }
  void close_outputs() noexcept { recorder_.close_outputs(); }
  // The last run.json; a failure to write it fails the run and says so in r.
  void finish_folder(RunResult& r);

 private:
  friend LinearPositions linear_equilibrium(Simulation& sim, double strain);  // linear_statics.hpp
  void register_observables();
  void check_progress_names();                     // run_progress.cpp: measure.progress
  void setup_progress(ProgressLine& p) const;      // its limits and observables
  void warn_unsaved_history();
  void write_checkpoint();
  void save_run_state(CheckpointWriter& w) const;                        // checkpoint.cpp
  void restore_run_state(CheckpointReader& r, const std::string& file);  // checkpoint.cpp

  const Scene& scene_;
  PluginCatalog& catalog_;  // loaded the plugins' libraries; outlives the simulation
  World world_;
  PluginSet plugins_;
  Assembly assembly_;
  LoadClock clock_;
  ForceEvaluator forces_;
  HealthChecks health_;
  Measurement measure_;
  std::unique_ptr<QuasiStaticDriver> qs_;  // scenes with a quasi_static block
  std::unique_ptr<OneBreakDriver> one_break_;  // quasi_static method one_break (one_break_driver.hpp)
  Pipeline pipeline_;
  StopConditions stops_;
  RunRecorder recorder_;
  bool prepared_ = false;
  bool restarted_ = false;
  std::string restart_file_;  // for run.json
  std::int64_t restart_step_ = 0;
  // What run.json records of the run under way (dry_run.cpp): its log (command
  // line, warnings; set during run() only), start and end, the profile's stages.
  const RunLog* run_log_ = nullptr;
  std::string started_, ended_;
  bool profiled_ = false;
  std::vector<std::string> progress_names_;  // measure.progress, checked
};

}  // namespace fracdem
