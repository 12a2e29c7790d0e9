#include "run_recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "checkpoint_file.hpp"
#include "fracdem/output_file.hpp"

namespace fs = std::filesystem;

namespace fracdem {

namespace {

// Files an earlier run left in the output folder would mix with this run's
// frames; remove exactly the names fracdem writes, nothing else.
bool is_output_name(const std::string& name) {
  static const std::regex ours(
      R"((scene\.pvd|observables\.csv|breaks\.csv|run\.json|scene\.resolved\.yaml|(particles|bonds|polygons|breaks|walls)_[0-9]+\.vtp)(\.tmp)?)");
  return std::regex_match(name, ours);
}

// All of them for a run from the start; for a restart only the temporary
// files a killed run left half-written (its complete files it continues).
void remove_previous_output(const std::string& dir, bool temporaries_only) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!it->is_regular_file() || !is_output_name(name)) continue;
    if (!temporaries_only || it->path().extension() == ".tmp") fs::remove(it->path(), ec);
  }
}

// A scene file kept in the output folder under a name the run writes
// (run.json, scene.resolved.yaml) would be deleted or overwritten.
void refuse_scene_among_outputs(const std::string& scene_file, const std::string& dir) {
  std::error_code ec;
  const fs::path scene(scene_file);
  if (scene_file.empty() || !fs::exists(scene, ec) || !is_output_name(scene.filename().string())) return;
  if (fs::equivalent(fs::absolute(scene).parent_path(), dir, ec))
    throw OutputError("the scene file " + scene_file + " lies in the output folder " + dir +
                      " under the name of a file the run writes, and would be overwritten: move or rename it, or "
                      "give another --out");
}

// step_000000001000.fdc: 1000; -1 for a name that is not a checkpoint's.
std::int64_t checkpoint_step(const std::string& name) {
  static const std::regex ours(R"(step_([0-9]+)\.fdc(\.tmp)?)");
  std::smatch m;
  return std::regex_match(name, m, ours) ? std::stoll(m[1].str()) : -1;
}

// Space for the last run.json on a full disk (it is a few kB).
constexpr long long kRunJsonReserve = 64 * 1024;

}  // namespace

RunRecorder::RunRecorder(const Scene& scene, World& world, PluginSet& plugins, const Measurement& measure,
                         const std::int64_t* load_step)
    : scene_(scene), world_(world), plugins_(plugins), measure_(measure), load_step_(load_step) {
  reset_schedule();  // a session stepped by hand checkpoints the schedule too
}

void RunRecorder::open_folder(const std::string& out_dir, bool restarted, const std::string& run_json) {
  FolderLock lock = FolderLock::acquire(out_dir, "run", kRunJsonReserve);
  std::vector<const Wall*> walls(plugins_.walls.begin(), plugins_.walls.end());
  auto context = std::make_unique<OutputContext>(OutputContext{world_, last_, out_dir, plugins_.bond_names,
                                                               std::move(walls), [this] { return measure_.clock().now(); }});
  out_dir_ = out_dir;
  context_ = std::move(context);
  checkpoint_dir_ = out_dir + "/checkpoints";
  try {
    // A restarted run continues the files of the run it restarts (the outputs
    // cut them back to the checkpoint in their open()), once all can.
    refuse_scene_among_outputs(scene_.file, out_dir);
    if (restarted) check_resume();
    remove_previous_output(out_dir, restarted);
    remove_checkpoints_after(restarted ? world_.step : -1);
    write_file_atomic(out_dir + "/scene.resolved.yaml", emit_yaml(scene_.resolved));
    write_run_json(run_json);
  } catch (...) {
    context_.reset();
    checkpoint_dir_.clear();
    throw;
  }
  lock_ = std::move(lock);
  if (scene_.checkpoint) {
    checkpoint_every_ = scene_.checkpoint->integer("every");
    checkpoint_keep_ = scene_.checkpoint->integer("keep");
  }
}

void RunRecorder::check_resume() const {
  for (const auto* o : plugins_.outputs) o->check_resume(*context_);
  for (const auto* a : plugins_.analyses) a->check_resume(out_dir_);
}

// Checkpoints of an earlier run (from the start: all; restarted at `step`:
// those past it) belong to another timeline: left there, the rotation would
// keep them and delete this run's own.
void RunRecorder::remove_checkpoints_after(std::int64_t step) const {
  std::error_code ec;
  for (fs::directory_iterator it(checkpoint_dir_, ec), end; !ec && it != end; it.increment(ec))
    if (checkpoint_step(it->path().filename().string()) > step) fs::remove(it->path(), ec);
}

std::string RunRecorder::finish_folder(const std::string& run_json) noexcept {
  std::string error;
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      write_run_json(run_json);
      error.clear();
      break;
    } catch (const std::exception& e) {
      error = e.what();
      release_space_reserve();  // a full disk: the reserve makes room for run.json
    }
  }
  lock_.release();
  return error;
}
void RunRecorder::write_run_json(const std::string& text) { write_file_atomic(out_dir_ + "/run.json", text); }

void RunRecorder::reset_schedule() {
  state.written.assign(plugins_.outputs.size(), -1);
  state.recorded = -1;
}

void RunRecorder::open_outputs() {
  for (auto* o : plugins_.outputs) {
    o->open(*context_);
    ++outputs_opened_;
  }
  for (auto* a : plugins_.analyses) {
    a->open(out_dir_);
    ++analyses_opened_;
  }
}

// Outputs are due every `every` steps, or every `every` load steps in a
// quasi-static run (whose rows are its relaxed load steps). Each output
// remembers the step it last wrote, so the forced write at the end completes
// every output (a VTK frame not due on the last load step) without writing a
// row twice; the analyses record once per written step.
bool RunRecorder::due(std::size_t k, bool force) const {
  const std::int64_t counter = load_step_ ? *load_step_ : world_.step;
  return state.written[k] != world_.step && (force || counter % plugins_.outputs[k]->every() == 0);
}

const Observables& RunRecorder::record(bool force, bool always_observe) {
  const auto& outputs = plugins_.outputs;
  bool any = false;
  if (context_)
    for (std::size_t k = 0; k < outputs.size(); ++k) any |= due(k, force);
  if (always_observe || any) last_ = measure_.observe();
  if (!any) return last_;
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (due(k, force)) outputs[k]->write(*context_), state.written[k] = world_.step;
  if (state.recorded != world_.step) {
    for (auto* a : plugins_.analyses) a->record(world_, last_);
    state.recorded = world_.step;
  }
  return last_;
}

void RunRecorder::close_outputs() noexcept {
  for (std::size_t k = 0; k < outputs_opened_; ++k) plugins_.outputs[k]->close(*context_);
  for (std::size_t k = 0; k < analyses_opened_; ++k) plugins_.analyses[k]->close();
  outputs_opened_ = analyses_opened_ = 0;
}

void RunRecorder::write_checkpoint(const std::function<std::vector<CheckpointSection>()>& state_now) {
  if (checkpoint_dir_.empty() || last_checkpoint_ == world_.step) return;
  fs::create_directories(checkpoint_dir_);
  char name[64];
  std::snprintf(name, sizeof name, "step_%012lld.fdc", static_cast<long long>(world_.step));
  write_checkpoint_file(checkpoint_dir_ + "/" + name, state_now());
  last_checkpoint_ = world_.step;
  // Keep the newest `keep`: names sort by step.
  std::vector<fs::path> all;
  std::error_code ec;
  for (fs::directory_iterator it(checkpoint_dir_, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".fdc" && checkpoint_step(it->path().filename().string()) >= 0)
      all.push_back(it->path());
  std::sort(all.begin(), all.end());
  for (std::size_t k = 0; k + static_cast<std::size_t>(checkpoint_keep_) < all.size(); ++k) fs::remove(all[k], ec);
}

}  // namespace fracdem
