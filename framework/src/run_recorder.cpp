// The run recorder of a Simulation: the output folder, the output schedule
// (which output writes at which step), the analyses' own files and run.json.
// Used by the dynamic and quasi-static drivers and by a Session stepped by hand.

#include <filesystem>
#include <regex>

#include "fracdem/atomic_file.hpp"
#include "simulation.hpp"

namespace fs = std::filesystem;

namespace fracdem {

namespace {

// Files an earlier run left in the output folder would mix with this run's
// frames; remove exactly the names fracdem writes, nothing else.
void remove_previous_output(const std::string& dir) {
  static const std::regex ours(
      R"((scene\.pvd|observables\.csv|breaks\.csv|run\.json|scene\.resolved\.yaml|(particles|bonds|polygons)_[0-9]+\.vtp)(\.tmp)?)");
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && std::regex_match(it->path().filename().string(), ours)) fs::remove(it->path(), ec);
}

}  // namespace

void Simulation::open_folder(const std::string& out_dir) {
  out_dir_ = out_dir;
  fs::create_directories(out_dir);
  // A restarted run continues the files of the run it restarts (the outputs
  // cut them back to the checkpoint in their restore()).
  if (!restarted_) remove_previous_output(out_dir);
  checkpoint_dir_ = out_dir + "/checkpoints";
  if (scene_.checkpoint) {
    checkpoint_every_ = scene_.checkpoint->integer("every");
    checkpoint_keep_ = scene_.checkpoint->integer("keep");
  }
  write_file_atomic(out_dir + "/scene.resolved.yaml", emit_yaml(scene_.resolved));
  write_file_atomic(out_dir + "/run.json", run_json(nullptr, 0, "running"));
  output_context_ = std::make_unique<OutputContext>(OutputContext{world_, recorded_obs_, out_dir, bond_names_});
}

void Simulation::reset_output_schedule() {
  written_.assign(outputs_.size(), -1);
  recorded_ = -1;
}

void Simulation::open_outputs() {
  for (auto* o : outputs_) {
    o->open(*output_context_);
    ++outputs_opened_;
  }
  for (auto* a : analyses_) {
    a->open(out_dir_);
    ++analyses_opened_;
  }
}

// Outputs are due every `every` steps, or every `every` load steps in a
// quasi-static run (whose rows are its relaxed load steps). Each output
// remembers the step it last wrote, so the forced write at the end completes
// every output (a VTK frame not due on the last load step) without writing a
// row twice; the analyses record once per written step.
bool Simulation::output_due(std::size_t k, bool force) const {
  const std::int64_t counter = quasi_static_ ? load_step_ : world_.step;
  return written_[k] != world_.step && (force || counter % outputs_[k]->every() == 0);
}

const Observables& Simulation::record(bool force, bool always_observe) {
  bool due = false;
  if (output_context_ && !outputs_.empty())
    for (std::size_t k = 0; k < outputs_.size(); ++k) due |= output_due(k, force);
  if (always_observe || due) recorded_obs_ = observe();
  if (!due) return recorded_obs_;
  for (std::size_t k = 0; k < outputs_.size(); ++k)
    if (output_due(k, force)) outputs_[k]->write(*output_context_), written_[k] = world_.step;
  if (recorded_ != world_.step) {
    for (auto* a : analyses_) a->record(world_, recorded_obs_);
    recorded_ = world_.step;
  }
  return recorded_obs_;
}

void Simulation::close_outputs() noexcept {
  for (std::size_t k = 0; k < outputs_opened_; ++k) outputs_[k]->close(*output_context_);
  for (std::size_t k = 0; k < analyses_opened_; ++k) analyses_[k]->close();
  outputs_opened_ = analyses_opened_ = 0;
}

void Simulation::finish_folder(const RunResult& result) {
  const char* st = result.status == RunStatus::Completed     ? "completed"
                   : result.status == RunStatus::Interrupted ? "interrupted"
                                                             : "failed";
  write_file_atomic(out_dir_ + "/run.json", run_json(&result, result.wall_seconds, st));
}

}  // namespace fracdem
