// The kernel's parts put together (simulation.hpp): construction in dependency
// order, the observables every run has, prepare() and the run.

#include "simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>

#include "driver_context.hpp"
#include "fracdem/run_log.hpp"
#include "one_break_driver.hpp"
#include "run_report.hpp"

namespace fracdem {

Simulation::Simulation(const Scene& scene, PluginCatalog& catalog)
    : scene_(scene),
      catalog_(catalog),
      plugins_(scene),
      assembly_(assemble(scene, plugins_, world_)),
      clock_{&world_, scene.quasi_static.has_value(), 0.0},
      forces_(scene, world_, plugins_, clock_),
      health_(scene, world_, *plugins_.integrator),
      measure_(scene, world_, plugins_, clock_),
      qs_(scene.quasi_static ? std::make_unique<QuasiStaticDriver>(scene, world_, plugins_, measure_, forces_, clock_)
                             : nullptr),
      pipeline_(scene, world_, plugins_, forces_, assembly_.broad_phase.get(), clock_,
                qs_ ? std::function<void()>([this] { qs_->hold_prescribed(); }) : std::function<void()>(),
                assembly_.bond_energies),
      stops_(scene, world_, measure_, health_, forces_, plugins_),
      recorder_(scene, world_, plugins_, measure_, qs_ ? &qs_->state.load_step : nullptr) {
  register_observables();
  pipeline_.set_break_strain([this] { return measure_.strain(); });
  // The until conditions name observables: checked before any step (the
  // analyses evaluate once here, as they always have).
  if (qs_) qs_->setup(measure_.observe().names), qs_->set_mode(&health_.mode());
  if (qs_ && steps_by_one_break(*scene.quasi_static)) {
    one_break_ = std::make_unique<OneBreakDriver>(scene, world_, plugins_, measure_, forces_, clock_, *qs_);
    one_break_->setup();
  }
  check_progress_names();
}

Simulation::~Simulation() = default;

// The kernel's columns of observables.csv, in the order they have always had:
// clock, strain and stress, bonds, energies; the quasi-static driver's; the
// residual; each wall's force and displacement. Analyses follow (measurement.cpp).
void Simulation::register_observables() {
  auto& m = measure_;
  m.add("time", [this] { return world_.time; });
  m.add("step", [this] { return static_cast<double>(world_.step); });
  m.add("dt", [this] { return world_.dt; });
  m.add("strain", [this] { return measure_.strain(); });
  m.add("stress", [this] { return measure_.stress(); });
  m.add("load", [this] { return measure_.load(); });
  m.add("broken_bonds", [this] { return static_cast<double>(world_.broken_count()); });
  m.add("intact_bonds", [this] {
    std::size_t bonds = 0;
    for (auto& t : world_.bonds) bonds += t.size();
    return static_cast<double>(bonds - world_.broken_count());
  });
  m.add("kinetic_energy", [this] { return measure_.kinetic_energy(); });
  m.add("potential_energy", [this] { return forces_.potential_energy(); });
  if (qs_) {
    m.add("load_step", [this] { return static_cast<double>(qs_->state.load_step); });
    m.add("relax_steps", [this] { return static_cast<double>(qs_->state.relax_steps); });
    m.add("relaxed", [this] { return qs_->state.relaxed ? 1.0 : 0.0; });
  }
  if (forces_.tracks_residual()) m.add("residual_force", [this] { return forces_.residual(); });
  for (std::size_t k = 0; k < plugins_.walls.size(); ++k) {
    const Wall* wl = plugins_.walls[k];
    const std::string w = "wall" + std::to_string(k);
    m.add(w + "_fx", [wl] { return wl->force().x; });
    m.add(w + "_fy", [wl] { return wl->force().y; });
    m.add(w + "_ux", [this, wl] { return wl->displacement(clock_.now()).x; });
    m.add(w + "_uy", [this, wl] { return wl->displacement(clock_.now()).y; });
  }
}

void Simulation::prepare() {
  if (prepared_) return;
  for (auto* l : plugins_.loadings) l->apply(world_, clock_.now());
  if (qs_) qs_->hold_prescribed();
  pipeline_.update_neighbors(true);
  health_.check_time_step([this] { forces_.compute(); });
  warn_unsaved_history();
  forces_.compute();
  plugins_.integrator->init(world_);
  prepared_ = true;
}

// A bond law that keeps history (has_history) but saves nothing would restart
// from a checkpoint without it, and the continued run would silently differ
// from the uninterrupted one: said before the run, from a trial save.
void Simulation::warn_unsaved_history() {
  for (std::size_t l = 0; l < plugins_.bond_laws.size(); ++l) {
    const BondLaw* law = plugins_.bond_laws[l];
    if (!law->has_history()) continue;
    CheckpointWriter trial;
    law->save(trial);
    if (!trial.sections.empty()) continue;
    const Block& b = scene_.bonds()[l];
    health_.warnings().push_back(b.where.file + ":" + std::to_string(b.where.line) + ":" +
                                 std::to_string(b.where.column) + ": warning: " + b.path + ": bond law '" + b.type +
                                 "' keeps history (has_history) but saves nothing in a checkpoint (BondLaw::save): "
                                 "a restarted run will not continue the uninterrupted one");
  }
}

void Simulation::write_checkpoint() {
  recorder_.write_checkpoint([this] { return checkpoint(); });
}

void Simulation::finish_folder(RunResult& r) {
  const char* st = r.status == RunStatus::Completed ? "completed" : r.status == RunStatus::Interrupted ? "interrupted"
                                                                                                      : "failed";
  const std::string error = recorder_.finish_folder(run_json(&r, r.wall_seconds, st));
  if (error.empty()) return;
  r.status = RunStatus::Failed;
  r.stop_reason += (r.stop_reason.empty() ? "" : "; and ") + error;
}

void Simulation::add_analysis(std::unique_ptr<Analysis> a) {
  a->init(world_);
  std::vector<std::string> columns = a->columns();
  const std::vector<std::string> known = measure_.names();
  for (const auto& c : columns)
    if (std::find(known.begin(), known.end(), c) != known.end() || std::count(columns.begin(), columns.end(), c) > 1)
      throw SessionError("Session::add_analysis: the column '" + c + "' exists already; the observables are " +
                         join(known));
  measure_.add_analysis_columns(std::move(columns));
  plugins_.add_analysis(std::move(a));
}

void Simulation::state_changed() {
  pipeline_.update_neighbors(true);
  forces_.compute();
  plugins_.integrator->init(world_);
}

std::int64_t Simulation::load_step() const { return qs_ ? qs_->state.load_step : 0; }

RunResult Simulation::run(const RunOptions& opts) {
  using Clock = std::chrono::steady_clock;
  omp_set_num_threads(std::max(1, opts.threads));
  RunResult result;
  const auto t0 = Clock::now();
  const bool write = !opts.out_dir.empty();
  // run.log: the runner's (with what it said before the run), or the run's own (a Python session).
  RunLog own_log;
  RunLog* log = write ? (opts.log ? opts.log : &own_log) : nullptr;
  run_log_ = log;
  // own_log ends with this call, also when the folder cannot be opened: run.json must not point at it later.
  struct Forget {
    const RunLog*& log;
    ~Forget() { log = nullptr; }
  } forget{run_log_};
  started_ = log ? log->started() : utc_now();
  ended_.clear();
  profiled_ = opts.profile;
  if (write) {
    open_folder(opts.out_dir);
    log->open(opts.out_dir, restarted_);
  }
  if (!restarted_) recorder_.reset_schedule();
  ProgressLine progress(opts.quiet, log);
  setup_progress(progress);
  DriverContext c{opts, result, progress, world_, pipeline_, stops_, recorder_, measure_, [this] { write_checkpoint(); }};
  // Quasi-static runs observe every load step (their stop conditions need it).
  const bool always_observe = qs_ != nullptr;
  try {
    if (write) recorder_.open_outputs();
    prepare();
    health_.check_state();
    // The first state is recorded once: a restarted run has it already.
    if (!restarted_) recorder_.record(true, always_observe);
    if (one_break_) one_break_->run(c);
    else if (qs_) qs_->run(c);
    else run_dynamic(c);
    // The guards once more on the final state: a run that ends between two
    // checks must not report success with a blown-up state.
    stops_.final_check();
    recorder_.record(true, always_observe);
    recorder_.close_outputs();
  } catch (const std::exception& e) {
    result.status = RunStatus::Failed;
    result.stop_reason = e.what();
    // Keep what was written readable: write the state that failed, close every output.
    try {
      recorder_.record(true, always_observe);
    } catch (...) {
    }
    recorder_.close_outputs();
  }
  result.steps = world_.step;
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  progress.finish();
  ended_ = utc_now();
  if (write) finish_folder(result);
  if (opts.profile) print_profile(pipeline_.stages(), forces_.parts(), world_.step, result.wall_seconds, log);
  return result;
}

}  // namespace fracdem
