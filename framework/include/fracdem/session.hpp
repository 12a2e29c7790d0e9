#pragma once
// The public driver API: load a scene, build it, step it, look at it, write
// and restore checkpoints, write its outputs. `fracdem run` is a program on
// this API (framework/runner/), and so is anything that embeds fracdem.
//
//   auto scene = fracdem::CheckedScene::from_file("scenes/lattice_tension.yaml");
//   fracdem::Session s(std::move(scene));
//   s.prepare();
//   s.step(100);
//   double stress = s.observable("stress");
//   auto x = s.particle_column("x");            // a read-only view of the kernel's column
//   s.write_checkpoint("lattice.fdc");
//
// Nothing here exposes a private type (no yaml-cpp); errors are the classes of
// fracdem/errors.hpp and CheckpointError (fracdem/checkpoint.hpp). A Session is
// used from one thread at a time; the kernel's own threads are set per run.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fracdem/checkpoint.hpp"
#include "fracdem/errors.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/scene_value.hpp"
#include "fracdem/world.hpp"

namespace fracdem {

// What the command line's --set and --seed do, for scenes loaded in code.
struct LoadOptions {
  std::vector<std::string> set;       // "key.path=value", applied before validation
  std::optional<std::uint64_t> seed;  // replaces the scene's seed
};

// A scene read and checked against the schema of every plugin it names, every
// default filled in. Loading reports every error at once (SceneError); nothing
// is allocated for the model until a Session builds it. Copies share the scene.
class CheckedScene {
 public:
  static CheckedScene from_file(const std::string& path, const LoadOptions& opts = {});
  // `name` stands in for the file name in messages and in run.json.
  static CheckedScene from_text(const std::string& text, const std::string& name, const LoadOptions& opts = {});
  static CheckedScene from_value(const SceneValue& value, const std::string& name, const LoadOptions& opts = {});

  const std::string& file() const;
  std::uint64_t seed() const;
  bool quasi_static() const;
  // The resolved scene as YAML (scene.resolved.yaml), rerunnable as it stands;
  // with `seed`, the same scene with that seed.
  std::string resolved_yaml() const;
  std::string resolved_yaml(std::uint64_t seed) const;

  struct Impl;
  explicit CheckedScene(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const std::shared_ptr<const Impl>& impl() const { return impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// A checkpoint file read back: its sections and the scene that wrote it.
struct CheckpointFile {
  std::string path;
  std::string scene_text;  // the resolved scene stored in it
  std::string scene_file;  // the scene file it came from
  std::vector<CheckpointSection> sections;
};
// Reads and checks a checkpoint file (format, checksum); throws CheckpointError.
CheckpointFile read_checkpoint(const std::string& path);
// Writes `sections` atomically: a file of that name stays intact until the new one is on disk.
void write_checkpoint(const std::string& path, const std::vector<CheckpointSection>& sections);

class RunLog;

struct RunSettings {
  std::string out_dir;   // empty: write nothing
  int threads = 1;
  bool quiet = false;    // no progress line
  bool profile = false;  // time per stage at the end
  const std::atomic<bool>* interrupt = nullptr;  // set by a signal handler: stop after this step
  // run.log of the folder (fracdem/run_log.hpp): the runner's, which has its
  // lines said before the run; nullptr: the run keeps one of its own.
  RunLog* log = nullptr;
  // A watcher between steps (a script's callback): called every `watch_every`
  // steps of a dynamic run and after every `watch_every`-th load step of a
  // quasi-static one, after that step's outputs. Returning false ends the run
  // there as a stop condition would (status Completed, stop_reason "stopped by
  // the watcher", final outputs written). An exception from it fails the run
  // like any other (outputs closed, run.json "failed"); a caller that must see
  // its own exception catches it inside the watcher and returns false.
  std::function<bool()> watch;
  std::int64_t watch_every = 0;  // 0: never called
};

enum class RunStatus { Completed, Interrupted, Failed };

struct RunResult {
  RunStatus status = RunStatus::Completed;
  std::string stop_reason;  // which stop condition ended the run, or the error
  std::int64_t steps = 0;
  double wall_seconds = 0;
};

class Simulation;

class Session {
 public:
  // Builds the world and every plugin of the scene (throws BuildError).
  explicit Session(const CheckedScene& scene);
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  const CheckedScene& scene() const { return scene_; }

  // --- Stepping -----------------------------------------------------------
  // Boundary conditions at t = 0, the first neighbour build, the time-step
  // check and the initial forces. Once; a restored session is prepared.
  void prepare();
  bool prepared() const;
  // n passes through the step pipeline (Wittel et al. Table 1). Needs prepare().
  void step(std::int64_t n = 1);
  // Steps until `stop` returns true (checked after every step) or max_steps
  // more steps ran; returns the steps taken. Needs prepare().
  std::int64_t step_until(const std::function<bool(const Session&)>& stop, std::int64_t max_steps);
  // The whole run as `fracdem run` does it: the scene's stop conditions, the
  // quasi-static driver when the scene has one, the outputs, checkpoints and
  // run.json into settings.out_dir, the guards against instability. A failure
  // of the run is reported in the result (status Failed), not thrown.
  RunResult run(const RunSettings& settings);

  // An analysis of the program's own (a Python callable, a C++ class): its
  // columns are added to the observables after the scene's analyses, written by
  // the CSV output and seen by callbacks. Before prepare() and before any output
  // opens; not checkpointed (a restored session adds it again). A column name
  // that exists already is a SessionError.
  void add_analysis(std::unique_ptr<Analysis> analysis);

  // --- Changing the state between steps --------------------------------------
  // The only writes: each keeps the kernel consistent (the forces of the new
  // state are evaluated and the integrator's history starts over from it, as
  // after prepare()). Needs prepare(); a wrong size, a non-finite value or an
  // unknown group is a SessionError.
  // Every particle's velocity (n values each); prescribed components are set
  // again by their loadings at the next step.
  void set_velocities(std::span<const double> vx, std::span<const double> vy);
  // Moves the generator's named group (World::group_names) rigidly by (dx, dy):
  // its positions change, its reference positions x0, y0 do not (a displacement).
  // Returns the number of particles moved.
  std::size_t move_group(std::string_view group, double dx, double dy);

  // --- Looking --------------------------------------------------------------
  const World& world() const;
  const ParticleState& particles() const;
  std::span<const BondTable> bond_tables() const;
  const ContactTable& contacts() const;
  std::span<const BreakEvent> breaks() const;
  // A particle column by name (x, y, x0, y0, vx, vy, fx, fy, mass, inv_mass_x,
  // inv_mass_y, radius, theta, theta0, omega, torque, inertia, inv_inertia):
  // a view of the kernel's own storage, valid until the next step. An unknown
  // name, or a rotation column of a scene without rotations, is a SessionError.
  std::span<const double> particle_column(std::string_view name) const;
  std::vector<std::string> particle_column_names() const;
  // The observables of the current state (kernel, loadings, walls, analyses),
  // computed on request.
  Observables observables() const;
  double observable(const std::string& name) const;  // unknown name: SessionError
  std::vector<std::string> observable_names() const;
  std::int64_t step_count() const;
  double time() const;
  bool quasi_static() const;
  // The strain the loadings impose now (the observable "strain"), and the
  // quasi-static driver's load step (0 in a dynamic run): cheap, unlike
  // observables().
  double applied_strain() const;
  std::int64_t load_step() const;

  // --- Checkpoints -----------------------------------------------------------
  std::vector<CheckpointSection> checkpoint() const;
  void write_checkpoint(const std::string& path) const;
  // Puts a checkpoint's state into this freshly built session of the same
  // scene; the run then continues bit-identically. A checkpoint of another
  // scene or other plugins is refused (CheckpointError listing what differs)
  // unless allow_changes. Only before the first step.
  void restore(const CheckpointFile& file, bool allow_changes = false);
  bool restarted() const;

  // --- Outputs -------------------------------------------------------------
  // The scene's outputs and the analyses' own files into `out_dir`, for a
  // session stepped by hand: open once, write when you like (force: every
  // output, else those due at this step), close to leave complete files
  // (run.json says "completed"; the destructor closes too).
  void open_outputs(const std::string& out_dir);
  void write_outputs(bool force = true);
  void close_outputs();

  // --- Descriptions ------------------------------------------------------------
  std::string describe_pipeline() const;  // what `fracdem run --dry-run` prints
  // Warnings for the user (time step near the stability limit, a restart
  // despite a change); filled by prepare() and restore().
  const std::vector<std::string>& warnings() const;

 private:
  void require_prepared(const char* what) const;
  CheckedScene scene_;
  std::unique_ptr<Simulation> sim_;
  bool outputs_open_ = false;
};

}  // namespace fracdem
