#pragma once
// What a driver (the dynamic run loop, the quasi-static load steps) works
// with: the run's settings and result, and the kernel parts it calls.

#include <functional>

#include "fracdem/session.hpp"
#include "pipeline.hpp"
#include "run_recorder.hpp"
#include "run_report.hpp"
#include "stop_conditions.hpp"

namespace fracdem {

struct DriverContext {
  const RunSettings& opts;
  RunResult& result;
  ProgressLine& progress;
  World& world;
  Pipeline& pipeline;
  StopConditions& stops;
  RunRecorder& recorder;
  const Measurement& measure;
  std::function<void()> write_checkpoint;  // the whole state, now, into the run's checkpoint folder

  // Before a step, both drivers: a limit reached or an interrupt ends the run
  // (an interrupt after writing a checkpoint); false then, with result saying why.
  bool may_step() {
    if (const std::string why = stops.limit_reached(); !why.empty()) {
      result.stop_reason = why;
      return false;
    }
    if (StopConditions::interrupted(opts.interrupt)) {
      // Between two steps, the outputs of the last one written: a checkpoint
      // here restarts exactly; the final outputs come after it.
      write_checkpoint();
      result.status = RunStatus::Interrupted;
      result.stop_reason = "interrupted by a signal";
      return false;
    }
    return true;
  }

  // After a step (dynamic: `count` is the step; quasi-static: the load step):
  // the watcher, when one is due; false when it ends the run.
  bool watcher_continues(std::int64_t count) {
    if (!opts.watch || opts.watch_every <= 0 || count % opts.watch_every != 0) return true;
    if (opts.watch()) return true;
    result.stop_reason = "stopped by the watcher";
    return false;
  }
};

// The dynamic run: steps until a stop condition holds, writing the outputs as
// they come due and checkpoints on schedule (dynamic_driver.cpp).
void run_dynamic(DriverContext& c);

}  // namespace fracdem
