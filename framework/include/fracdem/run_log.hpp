#pragma once
// run.log: the record of what a run said, in its output folder. Every line
// the runner and the kernel print for a run goes through a RunLog: on the
// terminal (stderr) as before, and into OUT/run.log once the folder is open
// (lines said before that are kept and written first). The log begins with
// the command line, the start time and the host; progress lines are written
// as plain lines (no carriage-return redraws).
//
// A failed run.log write (a full disk; FRACDEM_FAULT_WRITE counts its writes)
// does not stop the run: the log says so once on stderr, keeps the warning for
// run.json, and writes no more; the run's own outputs fail on their own writes.

#include <string>
#include <vector>

#include "fracdem/output_file.hpp"

namespace fracdem {

class RunLog {
 public:
  RunLog();  // the command line from /proc/self/cmdline, the start time now
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // A line on stderr (unless on_terminal is false) and in run.log.
  void say(const std::string& line, bool on_terminal = true);
  // A warning: always on stderr, in run.log and in run.json's "warnings".
  void warn(const std::string& line);
  // Opens OUT/run.log: a new one, or after the lines of the run it continues.
  void open(const std::string& out_dir, bool continue_existing);
  void close() noexcept { file_.close(); }
  bool is_open() const { return file_.is_open(); }

  const std::string& command_line() const { return command_line_; }
  const std::string& started() const { return started_; }  // ISO 8601 UTC
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void write(const std::string& text);
  std::string command_line_, started_, pending_;
  std::vector<std::string> warnings_;
  AppendFile file_;
  bool failed_ = false;
};

// The time now as ISO 8601 UTC (2025-01-31T12:00:00Z), and this machine's name.
std::string utc_now();
std::string host_name();
// The arguments of this process, shell-quoted where needed ("fracdem run a.yaml --set 'k=a b'").
std::string process_command_line();

}  // namespace fracdem
