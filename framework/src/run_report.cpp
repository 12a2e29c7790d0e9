#include "run_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>
#include <cstdio>
#include <string>

#include "stage.hpp"

namespace fracdem {

ProgressLine::ProgressLine(bool quiet, std::int64_t max_steps, double max_time)
    : quiet_(quiet), tty_(isatty(STDERR_FILENO)), max_steps_(max_steps), max_time_(max_time),
      start_(Clock::now()), last_(start_) {}

void ProgressLine::update(const World& w, const std::function<double()>& strain) {
  if (quiet_ || (w.step & 63) != 0) return;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed <= 1.0 || std::chrono::duration<double>(now - last_).count() <= (tty_ ? 0.5 : 10.0)) return;
  last_ = now;
  const double rate = w.step / elapsed;
  // Time left to the nearer of max_steps and max_time; other stop conditions may come first.
  double left = -1;
  if (max_steps_ > 0) left = (max_steps_ - w.step) / rate;
  if (max_time_ > 0 && w.dt > 0) {
    const double by_time = (max_time_ - w.time) / w.dt / rate;
    left = left < 0 ? by_time : std::min(left, by_time);
  }
  const double eps = strain();
  if (load_step_ && max_strain_ > 0 && eps > 0) {
    // Strain grows by one step per load step: time left in proportion (cracking
    // load steps take longer, so this is a lower estimate while cracks form).
    const double by_strain = elapsed * (max_strain_ - eps) / eps;
    left = left < 0 ? by_strain : std::min(left, by_strain);
  }
  const std::string eta = left < 0 ? "?"
                                   : std::to_string(static_cast<long>(left) / 60) + "m" +
                                         std::to_string(static_cast<long>(left) % 60) + "s";
  const std::string load =
      load_step_ ? "load step " + std::to_string(*load_step_) + "  " : std::string();
  const int n = std::fprintf(stderr, "%s%sstep %lld  t %.4g  strain %.4g  broken %zu  %.0f steps/s  ETA %s%s",
                             tty_ ? "\r" : "", load.c_str(), static_cast<long long>(w.step), w.time, eps,
                             w.broken_count(), rate, eta.c_str(), tty_ ? "   " : "\n");
  // A closed pipe or terminal (SIGPIPE ignored: EPIPE, EIO): the run goes on without a progress line.
  if (n < 0 || std::fflush(stderr) != 0) quiet_ = true;
  printed_ = true;
}

void ProgressLine::finish() {
  if (printed_ && tty_) std::fprintf(stderr, "\n");
}

void print_profile(const std::vector<Stage>& stages, const std::vector<Stage>& force_parts, std::int64_t steps,
                   double wall) {
  std::fprintf(stderr, "profile (%lld steps, %.3f s wall):\n", static_cast<long long>(steps), wall);
  // One name column for the stages and their indented parts, as wide as the longest name.
  int width = 0;
  for (const auto& s : stages) width = std::max(width, static_cast<int>(s.name.size()));
  for (const auto& p : force_parts) width = std::max(width, static_cast<int>(p.name.size()) + 2);
  auto line = [&](const Stage& s, int indent) {
    std::fprintf(stderr, "  %*s%-*s %9.3f s  %5.1f %%  %s\n", indent, "", width - indent, s.name.c_str(), s.seconds,
                 100.0 * s.seconds / std::max(wall, 1e-12), s.detail.c_str());
  };
  for (auto& s : stages) {
    line(s, 0);
    if (s.name != "III forces" || force_parts.size() < 2) continue;
    for (auto& part : force_parts) line(part, 2);
  }
}

}  // namespace fracdem
