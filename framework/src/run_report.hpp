#pragma once
// What a run tells the user while and after it runs: the progress line on
// stderr and the --profile table.

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "fracdem/world.hpp"

namespace fracdem {

struct Stage;

// "step 20288  t 5072  strain 0.1019  broken 4257  2025 steps/s  ETA 0m39s", after the
// first second of wall time; every half second rewritten in place on a terminal,
// every 10 s as a new line otherwise.
class ProgressLine {
 public:
  ProgressLine(bool quiet, std::int64_t max_steps, double max_time);
  // Cheap to call every step: looks at the clock only every 64 steps.
  void update(const World& w, const std::function<double()>& strain);
  // A quasi-static run: the line shows the load step, and the ETA comes from the
  // strain reached against max_strain (the nearer of it and max_steps).
  void set_quasi_static(double max_strain, const std::int64_t* load_step) {
    max_strain_ = max_strain;
    load_step_ = load_step;
  }
  void finish();  // ends an in-place line with a newline

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_, tty_, printed_ = false;
  std::int64_t max_steps_;
  double max_time_;
  double max_strain_ = 0;
  const std::int64_t* load_step_ = nullptr;
  Clock::time_point start_, last_;
};

// The stages in order (VI and VII, which the drivers run, included), stage III
// followed by its parts (indented).
void print_profile(const std::vector<Stage>& stages, const std::vector<Stage>& force_parts, std::int64_t steps,
                   double wall_seconds);

}  // namespace fracdem
