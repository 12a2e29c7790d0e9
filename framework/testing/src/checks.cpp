// The thread and restart checks (fracdem/testing/checks.hpp).
#include "fracdem/testing/checks.hpp"

#include <exception>

namespace fracdem::testing {

namespace {

// A run stepped by hand the way `fracdem run` steps it: outputs open into
// `out` (when given), the first state written, then after every step the
// outputs that are due; the full state recorded after prepare() and after
// every step.
class Driven {
 public:
  Driven(const CheckedScene& scene, const CheckOptions& o, const std::string& out) : s_(scene), out_(out) {
    if (o.perturb.any()) perturb(s_, o.perturb);
    s_.prepare();
    if (!out_.empty()) s_.open_outputs(out_), s_.write_outputs(false);
    frames.push_back(snapshot(s_, "step " + std::to_string(s_.step_count())));
  }
  // A fresh session restored from `file`; its outputs continue the files in `out`.
  Driven(const CheckedScene& scene, const CheckpointFile& file, const std::string& out) : s_(scene), out_(out) {
    s_.restore(file);
    if (!out_.empty()) s_.open_outputs(out_);
    frames.push_back(snapshot(s_, "step " + std::to_string(s_.step_count()) + " (restored)"));
  }
  void step_to(std::int64_t last) {
    while (s_.step_count() < last) {
      s_.step(1);
      if (!out_.empty()) s_.write_outputs(false);
      frames.push_back(snapshot(s_, "step " + std::to_string(s_.step_count())));
    }
  }
  void close() {
    if (!out_.empty()) s_.close_outputs();
  }
  Session& session() { return s_; }
  std::vector<Frame> frames;

 private:
  Session s_;
  std::string out_;
};

// The frames from step `from` on, for comparing runs that start at different steps.
std::vector<Frame> from_step(const std::vector<Frame>& frames, std::int64_t from) {
  std::vector<Frame> out;
  for (const auto& f : frames)
    if (static_cast<std::int64_t>(f.find("step")->values[0]) >= from) out.push_back(f);
  return out;
}

// The differences of two runs' frames, frame by frame: all of the first frame
// that differs, and how many frames differ in all.
void compare_runs(const std::vector<Frame>& a, const std::vector<Frame>& b, const std::string& what,
                  std::vector<std::string>& out) {
  if (a.size() != b.size()) {
    out.push_back(what + ": " + std::to_string(a.size()) + " recorded states against " + std::to_string(b.size()));
    return;
  }
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    auto d = differences({a[k]}, {b[k]}, what);
    if (d.empty()) continue;
    if (differing++ == 0) out.insert(out.end(), d.begin(), d.end());
  }
  if (differing > 1)
    out.push_back(what + ": " + std::to_string(differing) + " of the " + std::to_string(a.size()) +
                  " recorded states differ; the first is above");
}

std::string failed(const std::string& what, const std::exception& e) { return what + " failed: " + e.what(); }

}  // namespace

std::vector<std::string> thread_differences(const std::string& scene_text, std::int64_t steps,
                                            const CheckOptions& o) {
  std::vector<std::string> out;
  const std::string what = "one thread against " + std::to_string(o.threads);
  TemporaryFolder folder("fracdem_threads");
  const std::string a = o.outputs ? folder / "1" : "", b = o.outputs ? folder / std::to_string(o.threads) : "";
  std::vector<Frame> one, many;
  try {
    const CheckedScene scene = load(scene_text, o.load);
    {
      Threads t(1);
      Driven r(scene, o, a);
      r.step_to(steps);
      r.close();
      one = std::move(r.frames);
    }
    {
      Threads t(o.threads);
      Driven r(scene, o, b);
      r.step_to(steps);
      r.close();
      many = std::move(r.frames);
    }
  } catch (const std::exception& e) {
    return {failed("the thread check's run", e)};
  }
  compare_runs(one, many, what, out);
  if (o.outputs) {
    const auto files = folder_differences(a, b, what + ", output files");
    out.insert(out.end(), files.begin(), files.end());
  }
  if (!out.empty() && o.keep_failed) {
    folder.keep();
    out.push_back(what + ": the runs' output folders are kept in " + folder.path());
  }
  return out;
}

std::vector<std::string> restart_differences(const std::string& scene_text, std::int64_t steps, std::int64_t at_step,
                                             const CheckOptions& o) {
  if (at_step < 0 || at_step > steps)
    return {"restart check: the checkpoint step " + std::to_string(at_step) + " is not within the " +
            std::to_string(steps) + " steps"};
  std::vector<std::string> out;
  const std::string what = "uninterrupted against restarted at step " + std::to_string(at_step);
  TemporaryFolder folder("fracdem_restart");
  const std::string a = o.outputs ? folder / "uninterrupted" : "", b = o.outputs ? folder / "restarted" : "";
  const std::string file = folder / "checkpoint.fdc";
  std::vector<Frame> plain, restarted;
  try {
    const CheckedScene scene = load(scene_text, o.load);
    Threads t(1);
    {
      Driven r(scene, o, a);
      r.step_to(steps);
      r.close();
      plain = std::move(r.frames);
    }
    {
      // Cut off after the checkpoint, as a run that is killed: its outputs are
      // left as they are, the restart continues them.
      Driven r(scene, o, b);
      r.step_to(at_step);
      r.session().write_checkpoint(file);
      r.close();
    }
    Driven r(scene, read_checkpoint(file), b);
    r.step_to(steps);
    r.close();
    restarted = std::move(r.frames);
  } catch (const std::exception& e) {
    return {failed("the restart check's run", e)};
  }
  compare_runs(from_step(plain, at_step), restarted, what, out);
  if (o.outputs) {
    const auto files = folder_differences(a, b, what + ", output files");
    out.insert(out.end(), files.begin(), files.end());
  }
  if (!out.empty() && o.keep_failed) {
    folder.keep();
    out.push_back(what + ": the runs' output folders are kept in " + folder.path());
  }
  return out;
}

}  // namespace fracdem::testing
