#include "ensemble_realization.hpp"

#include <ctime>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace fracdem::runner {

namespace {

bool has_checkpoint(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir / "checkpoints", ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".fdc") return true;
  return false;
}

}  // namespace

void remove_checkpoints(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> old;
  for (fs::directory_iterator it(dir / "checkpoints", ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".fdc") old.push_back(it->path());
  for (const auto& p : old) fs::remove(p, ec);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return in ? s.str() : std::string();
}

RunJson read_run_json(const fs::path& p) {
  RunJson r;
  const std::string text = slurp(p);
  if (text.empty()) return r;
  // A run.json cut short (a run killed while the file was replaced cannot leave
  // one, but an old or foreign file can be anything) reads as no run.json.
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return r;
  r.present = true;
  if (auto it = j.find("status"); it != j.end() && it->is_string()) r.status = it->get<std::string>();
  if (auto it = j.find("steps"); it != j.end() && it->is_number_integer()) r.steps = it->get<long long>();
  if (auto it = j.find("wall_seconds"); it != j.end() && it->is_number()) r.wall_seconds = it->get<double>();
  return r;
}

// What an earlier invocation left in a realisation's folder decides what is to do:
// finished with this very scene → nothing; cut short (interrupted, killed, the
// machine went down) with this scene and a checkpoint → continue from it;
// anything else (failed, another scene, nothing) → run it from the start.
void decide(Realization& r) {
  const RunJson run = read_run_json(r.dir / "run.json");
  if (!run.present) return;
  const bool same_scene = slurp(r.dir / "scene.resolved.yaml") == r.resolved;
  const std::string& status = run.status;
  if (same_scene && status == "completed") {
    r.action = Realization::Action::Skip;
    r.status = "completed";
    r.earlier = true;
    r.message = "finished earlier";
    r.exit = "0";
    if (run.steps) r.steps = *run.steps;
    if (run.wall_seconds) r.wall = *run.wall_seconds;
  } else if (same_scene && status != "failed" && has_checkpoint(r.dir)) {
    r.action = Realization::Action::Restart;
  }
}

std::string failure_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last, last_error;
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind("== ", 0) == 0) continue;
    last = line;
    if (line.find("error") != std::string::npos) last_error = line;
  }
  return last_error.empty() ? last : last_error;
}

std::string csv_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

}  // namespace fracdem::runner
