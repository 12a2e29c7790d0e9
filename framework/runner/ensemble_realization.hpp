#pragma once
// One realisation of an ensemble and what its folder says about it: finished
// with this scene, cut short with a checkpoint to continue from, or to run.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fracdem::runner {

struct Realization {
  long index = 0;
  std::uint64_t seed = 0;
  std::filesystem::path dir, log;
  std::vector<std::string> sets;  // --set of the ensemble, then its own --set-realization
  std::string resolved;           // its scene.resolved.yaml as `fracdem run` will write it
  enum class Action { Run, Restart, Skip } action = Action::Run;  // what this invocation does with it
  std::string status = "pending";  // pending, running, completed, failed, interrupted
  std::string exit = "", message;
  long long steps = -1;
  double wall = 0;
  bool earlier = false;  // finished by an earlier invocation
};

// Reads r.dir (run.json, scene.resolved.yaml, checkpoints/) and sets r.action,
// and for one finished earlier its status, steps and wall time.
void decide(Realization& r);

// Removes the checkpoints an earlier run left in dir/checkpoints/.
void remove_checkpoints(const std::filesystem::path& dir);

// The line of a realisation's log that says what went wrong: its last error,
// else its last line.
std::string failure_line(const std::filesystem::path& log);

// Small file and text helpers of the ensemble's reports.
std::string slurp(const std::filesystem::path& p);

// What the ensemble reads of a realisation's run.json (nlohmann-json); present
// false when there is none or it does not parse.
struct RunJson {
  bool present = false;
  std::string status;
  std::optional<long long> steps;
  std::optional<double> wall_seconds;
};
RunJson read_run_json(const std::filesystem::path& p);

std::string csv_quoted(const std::string& s);
std::string now_utc();

}  // namespace fracdem::runner
