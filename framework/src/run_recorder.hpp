#pragma once
// The run recorder: the output folder (scene.resolved.yaml, run.json), the
// output schedule (which output writes at which step, and the analyses' own
// files), and the checkpoint schedule with its rotation. Used by the dynamic
// and quasi-static drivers and by a Session stepped by hand.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fracdem/folder_lock.hpp"
#include "fracdem/checkpoint.hpp"
#include "measurement.hpp"

namespace fracdem {

class RunRecorder {
 public:
  // load_step: the quasi-static driver's counter (outputs are due every
  // `every` load steps), or nullptr in a dynamic run (every `every` steps).
  RunRecorder(const Scene& scene, World& world, PluginSet& plugins, const Measurement& measure,
              const std::int64_t* load_step);

  // Takes the folder for this process (FolderLock), then, for a restart,
  // checks that every output can continue its files before touching any;
  // then writes scene.resolved.yaml and run.json ("running"). A run from the
  // start removes the files and checkpoints an earlier run left there; a
  // restart removes the checkpoints past its own step (another timeline).
  void open_folder(const std::string& out_dir, bool restarted, const std::string& run_json);
  // The last run.json, then the folder's lock released. On a full disk the
  // space reserve is freed to write it; returns the error when even that fails.
  std::string finish_folder(const std::string& run_json) noexcept;
  bool folder_open() const { return context_ != nullptr; }
  const std::string& out_dir() const { return out_dir_; }
  void reset_schedule();  // nothing written yet (a run from the start)
  void open_outputs();
  // Writes the outputs due at this step (every one with force) and the
  // analyses' record of it; observes only then, or always with always_observe.
  // Returns the last observation.
  const Observables& record(bool force, bool always_observe);
  void close_outputs() noexcept;
  void write_run_json(const std::string& text);  // run.json, atomically

  // Checkpoints into OUT/checkpoints every `every` steps (load steps), the newest `keep` kept.
  bool checkpoint_due(std::int64_t counter) const { return checkpoint_every_ > 0 && counter % checkpoint_every_ == 0; }
  void write_checkpoint(const std::function<std::vector<CheckpointSection>()>& state);
  std::int64_t last_checkpoint() const { return last_checkpoint_; }
  const Observables& last() const { return last_; }  // the last observation (the progress line shows it)

  // The schedule's memory (checkpointed): the step each output last wrote, and
  // the step the analyses last recorded.
  struct State {
    std::vector<std::int64_t> written;
    std::int64_t recorded = -1;
  } state;

 private:
  bool due(std::size_t k, bool force) const;
  void check_resume() const;
  void remove_checkpoints_after(std::int64_t step) const;

  const Scene& scene_;
  World& world_;
  PluginSet& plugins_;
  const Measurement& measure_;
  const std::int64_t* load_step_;
  std::string out_dir_;
  FolderLock lock_;  // while a folder is open
  Observables last_;
  std::unique_ptr<OutputContext> context_;  // while a folder is open
  std::size_t outputs_opened_ = 0, analyses_opened_ = 0;
  std::string checkpoint_dir_;  // empty: no checkpoints (no output folder)
  std::int64_t checkpoint_every_ = 0, checkpoint_keep_ = 2, last_checkpoint_ = -1;
};

}  // namespace fracdem
