#include "run_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "fracdem/run_log.hpp"
#include "stage.hpp"

namespace fracdem {

ProgressLine::ProgressLine(bool quiet, RunLog* log)
    : quiet_(quiet), tty_(isatty(STDERR_FILENO)), log_(log), start_(Clock::now()), first_time_(start_),
      last_terminal_(start_), last_log_(start_) {}

std::string format_duration(double s) {
  const long t = static_cast<long>(s + 0.5);
  char b[48];
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%lds", t);
  return b;
}

std::string ProgressLine::text(const World& w, double elapsed, const std::function<double()>& strain) {
  const auto now = Clock::now();
  const double rate = elapsed > 0 ? w.step / elapsed : 0.0;
  std::string eta = "?";
  if (limits_) {
    const LimitProgress p = limits_();
    const double left = eta_seconds(std::chrono::duration<double>(now - first_time_).count(), first_, p);
    if (left >= 0) eta = (p.may_stop_sooner ? "<=" : "") + format_duration(left);
  }
  char head[96];
  std::snprintf(head, sizeof head, "step %lld  t %.4g  ", static_cast<long long>(w.step), w.time);
  std::string shown;
  if (shown_) {
    shown = shown_();
  } else {
    char b[96];
    std::snprintf(b, sizeof b, "strain %.4g  broken %zu", strain(), w.broken_count());
    shown = b;
  }
  char tail[64];
  std::snprintf(tail, sizeof tail, "  %.0f steps/s  ETA %s", rate, eta.c_str());
  const std::string load = load_step_ ? "load step " + std::to_string(*load_step_) + "  " : std::string();
  return load + head + shown + tail;
}

void ProgressLine::update(const World& w, const std::function<double()>& strain) {
  const bool logging = log_ && log_->is_open();
  if ((quiet_ && !logging) || (w.step & 63) != 0) return;
  const auto now = Clock::now();
  if (first_step_ < 0) {  // the pace of the ETA is measured from here (a restart starts part of the way)
    first_step_ = w.step;
    first_time_ = now;
    if (limits_) first_ = limits_();
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed <= 1.0) return;
  auto since = [&now](Clock::time_point t) { return std::chrono::duration<double>(now - t).count(); };
  const bool to_terminal = !quiet_ && since(last_terminal_) > (tty_ ? 0.5 : 10.0);
  const bool to_log = logging && since(last_log_) > 10.0;
  if (!to_terminal && !to_log) return;
  const std::string line = text(w, elapsed, strain);
  if (to_log) {
    last_log_ = now;
    log_->say(line, false);
  }
  if (!to_terminal) return;
  last_terminal_ = now;
  const int n = std::fprintf(stderr, "%s%s%s", tty_ ? "\r" : "", line.c_str(), tty_ ? "   " : "\n");
  // A closed pipe or terminal (SIGPIPE ignored: EPIPE, EIO): the run goes on without a progress line.
  if (n < 0 || std::fflush(stderr) != 0) quiet_ = true;
  printed_ = true;
}

void ProgressLine::finish() {
  if (printed_ && tty_ && !quiet_) std::fprintf(stderr, "\n");
}

void ProgressLine::warn(const std::string& line) {
  if (printed_ && tty_ && !quiet_) std::fprintf(stderr, "\n");  // not onto the in-place line
  printed_ = false;
  if (log_) log_->warn(line);
  else std::fprintf(stderr, "%s\n", line.c_str());
}

void print_profile(const std::vector<Stage>& stages, const std::vector<Stage>& force_parts, std::int64_t steps,
                   double wall, RunLog* log) {
  auto say = [log](const std::string& s) {
    if (log) log->say(s);
    else std::fprintf(stderr, "%s\n", s.c_str());
  };
  char b[1024];
  std::snprintf(b, sizeof b, "profile (%lld steps, %.3f s wall):", static_cast<long long>(steps), wall);
  say(b);
  // One name column for the stages and their indented parts, as wide as the longest name.
  int width = 0;
  for (const auto& s : stages) width = std::max(width, static_cast<int>(s.name.size()));
  for (const auto& p : force_parts) width = std::max(width, static_cast<int>(p.name.size()) + 2);
  auto line = [&](const Stage& s, int indent) {
    std::snprintf(b, sizeof b, "  %*s%-*s %9.3f s  %5.1f %%  %s", indent, "", width - indent, s.name.c_str(), s.seconds,
                  100.0 * s.seconds / std::max(wall, 1e-12), s.detail.c_str());
    say(b);
  };
  for (auto& s : stages) {
    line(s, 0);
    if (s.name != "III forces" || force_parts.size() < 2) continue;
    for (auto& part : force_parts) line(part, 2);
  }
}

}  // namespace fracdem
