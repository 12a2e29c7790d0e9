// The dynamic driver: the run loop of a scene without a quasi_static block.

#include <chrono>

#include "driver_context.hpp"

namespace fracdem {

void run_dynamic(DriverContext& c) {
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  World& w = c.world;
  while (c.may_step()) {
    c.pipeline.step(c.opts.profile);
    const auto tu = Clock::now();
    c.stops.after_step();
    const bool split = c.stops.broken_in_two_after_step();
    c.pipeline.updates().seconds += seconds_since(tu);
    const auto to = Clock::now();
    c.recorder.record(false, false);
    c.pipeline.observe().seconds += seconds_since(to);
    if (c.recorder.checkpoint_due(w.step)) c.write_checkpoint();
    if (split) {
      c.result.stop_reason = "broken in two";
      return;
    }
    if (const std::string eq = c.stops.equilibrium(); !eq.empty()) {
      c.result.stop_reason = eq;
      return;
    }
    if (!c.watcher_continues(w.step)) return;
    c.progress.update(w, [&c] { return c.measure.strain(); });
  }
}

}  // namespace fracdem
