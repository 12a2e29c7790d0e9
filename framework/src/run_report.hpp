#pragma once
// What a run tells the user while and after it runs: the progress line on
// stderr (and in run.log) and the --profile table.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fracdem/world.hpp"
#include "stop_conditions.hpp"

namespace fracdem {

struct Stage;
class RunLog;

// "step 20288  t 5072  strain 0.1019  broken 4257  2025 steps/s  ETA 0m39s", after the
// first second of wall time; on a terminal rewritten in place every half second,
// otherwise a new line every 10 s; in run.log a plain line every 10 s (also with
// --quiet). The ETA is that of the nearest limit of the scene (LimitProgress),
// "≤" before it when a condition without a measure may stop the run sooner.
class ProgressLine {
 public:
  ProgressLine(bool quiet, RunLog* log);
  // Cheap to call every step: looks at the clock only every 64 steps.
  void update(const World& w, const std::function<double()>& strain);
  // A quasi-static run: the line shows the load step.
  void set_quasi_static(const std::int64_t* load_step) { load_step_ = load_step; }
  // The fractions done of the scene's limits, for the ETA.
  void set_limits(std::function<LimitProgress()> limits) { limits_ = std::move(limits); }
  // The observables the scene names (measure.progress), "stress 0.0031  cracks 12",
  // in place of the default "strain ...  broken ...".
  void set_shown(std::function<std::string()> shown) { shown_ = std::move(shown); }
  void finish();  // ends an in-place line with a newline
  // A warning during the run: on a line of its own, in run.log and run.json.
  void warn(const std::string& line);

 private:
  using Clock = std::chrono::steady_clock;
  std::string text(const World& w, double elapsed, const std::function<double()>& strain);
  bool quiet_, tty_, printed_ = false;
  RunLog* log_;
  const std::int64_t* load_step_ = nullptr;
  std::function<LimitProgress()> limits_;
  std::function<std::string()> shown_;
  LimitProgress first_;
  std::int64_t first_step_ = -1;
  Clock::time_point start_, first_time_, last_terminal_, last_log_;
};

// The names of measure.progress: "strain, stress, segmentation_cracks" (commas or spaces).
std::vector<std::string> split_progress_names(const std::string& text);

// "1h02m", "3m09s", "41s": a duration for the ETA.
std::string format_duration(double seconds);

// The stages in order (VI and VII, which the drivers run, included), stage III
// followed by its parts (indented).
void print_profile(const std::vector<Stage>& stages, const std::vector<Stage>& force_parts, std::int64_t steps,
                   double wall_seconds, RunLog* log);

}  // namespace fracdem
