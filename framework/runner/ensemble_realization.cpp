#include "ensemble_realization.hpp"

#include <ctime>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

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

// A field of run.json (a flat value: "status": "completed", "steps": 123).
std::string json_field(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": (\"([^\"]*)\"|[-0-9.eE+]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return "";
  return m[2].matched ? m[2].str() : m[1].str();
}

// What an earlier invocation left in a realisation's folder decides what is to do:
// finished with this very scene → nothing; cut short (interrupted, killed, the
// machine went down) with this scene and a checkpoint → continue from it;
// anything else (failed, another scene, nothing) → run it from the start.
void decide(Realization& r) {
  const std::string run_json = slurp(r.dir / "run.json");
  if (run_json.empty()) return;
  const bool same_scene = slurp(r.dir / "scene.resolved.yaml") == r.resolved;
  const std::string status = json_field(run_json, "status");
  if (same_scene && status == "completed") {
    r.action = Realization::Action::Skip;
    r.status = "completed";
    r.earlier = true;
    r.message = "finished earlier";
    r.exit = "0";
    if (auto s = json_field(run_json, "steps"); !s.empty()) r.steps = std::atoll(s.c_str());
    if (auto w = json_field(run_json, "wall_seconds"); !w.empty()) r.wall = std::atof(w.c_str());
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
