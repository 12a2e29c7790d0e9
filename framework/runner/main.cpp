// The fracdem command line: run, check, plugins, help (parsed in cli.cpp);
// ensemble lives in ensemble.cpp.

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "cli.hpp"
#include "ensemble.hpp"
#include "fracdem/catalog.hpp"
#include "fracdem/revision.hpp"
#include "fracdem/run_log.hpp"
#include "fracdem/session.hpp"
#include "fracdem/version.hpp"

namespace fs = std::filesystem;
using namespace fracdem;

namespace {

// Exit statuses, documented in docs/user-guide.md.
// An interrupted run exits with 128 + the signal: 130 (SIGINT), 143 (SIGTERM),
// 129 (SIGHUP), 138 (SIGUSR1), 152 (SIGXCPU).
constexpr int kExitOk = 0, kExitUsage = 1, kExitBadScene = 2, kExitRunFailed = 3;

std::atomic<bool> g_interrupt{false};
std::atomic<int> g_signal{0};

// The first stop signal asks the run to stop after the current step (it then
// writes a checkpoint and its final output); a second one ends the process at once.
extern "C" void on_signal(int sig) {
  g_signal.store(sig);
  if (g_interrupt.exchange(true)) {
    std::signal(sig, SIG_DFL);  // a second signal ends the process at once
    std::raise(sig);
  }
}

// The signals a user or a batch system sends to end a job (Slurm and PBS
// send SIGTERM or SIGUSR1 before SIGKILL, a CPU limit SIGXCPU, a closed
// terminal SIGHUP) all stop the run cleanly with a checkpoint. A closed pipe
// on stdout or stderr must not kill a simulation: SIGPIPE is ignored, and
// the progress line stops once its stream fails (run_report.cpp); main()
// ignores SIGPIPE before it prints anything.
void catch_stop_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGUSR1, SIGXCPU}) std::signal(sig, on_signal);
}

// A FRACDEM_PLUGIN_PATH folder that does not exist is a typo more often than
// not; its plugins would be reported unknown without a hint why.
std::vector<std::string> missing_plugin_folders() {
  std::vector<std::string> warnings;
  const char* env = std::getenv("FRACDEM_PLUGIN_PATH");
  if (!env) return warnings;
  const std::string s = env;
  for (std::size_t start = 0; start <= s.size();) {
    std::size_t end = s.find(':', start);
    if (end == std::string::npos) end = s.size();
    const std::string dir = s.substr(start, end - start);
    std::error_code ec;
    if (!dir.empty() && !fs::is_directory(dir, ec))
      warnings.push_back("fracdem: warning: FRACDEM_PLUGIN_PATH names " + dir + ", which is not a folder" +
                         (fs::exists(dir, ec) ? "" : " (it does not exist)"));
    start = end + 1;
  }
  return warnings;
}

using Args = runner::CommandLine;

int cmd_plugins(const Args& a) {
  std::vector<std::string> errors;
  if (a.markdown) {
    const std::string md = catalog::parameter_reference_markdown(errors);
    for (auto& e : errors) std::fprintf(stderr, "fracdem: error: %s\n", e.c_str());
    std::fputs(md.c_str(), stdout);
    return errors.empty() ? kExitOk : kExitBadScene;
  }
  if (!a.reference.empty()) {
    // One page per plugin into a folder (docs/reference/ through scripts/gen-docs).
    const auto pages = catalog::reference_pages(errors);
    for (auto& e : errors) std::fprintf(stderr, "fracdem: error: %s\n", e.c_str());
    for (const auto& [path, text] : pages) {
      const fs::path file = fs::path(a.reference) / path;
      fs::create_directories(file.parent_path());
      std::ofstream out(file, std::ios::binary);
      out << text;
      if (!out) {
        std::fprintf(stderr, "fracdem: error: cannot write %s\n", file.string().c_str());
        return kExitRunFailed;
      }
    }
    return errors.empty() ? kExitOk : kExitBadScene;
  }
  if (!a.describe.empty()) {
    const auto text = catalog::describe(a.describe, errors);
    for (auto& e : errors) std::fprintf(stderr, "fracdem: error: %s\n", e.c_str());
    if (!text) {
      std::fprintf(stderr, "fracdem: error: no plugin named '%s'; run 'fracdem plugins' for the list\n",
                   a.describe.c_str());
      return kExitUsage;
    }
    std::fputs(text->c_str(), stdout);
    return kExitOk;
  }
  const catalog::Listing all = catalog::list_plugins();
  for (auto& e : all.errors) std::fprintf(stderr, "fracdem: error: %s\n", e.c_str());
  std::string dirs;
  for (const auto& d : all.dirs) dirs += (dirs.empty() ? "" : ", ") + d;
  std::printf("plugin folders: %s\n", dirs.c_str());
  std::string fam;
  for (const auto& p : all.plugins) {
    if (p.family != fam) std::printf("%s%s:\n", fam.empty() ? "" : "\n", (fam = p.family).c_str());
    std::printf("  %-20s %-8s %s\n    %s\n", p.name.c_str(), p.version.c_str(), p.summary.c_str(), p.library.c_str());
  }
  return all.errors.empty() ? kExitOk : kExitBadScene;
}

// The checkpoint to restart from: FILE, or the newest readable step_*.fdc of a
// folder (an unreadable newer one, say cut short by a crash, is reported and skipped).
struct Restart {
  CheckpointFile file;
  std::string out_dir;
};

bool find_checkpoint(const std::string& where, Restart& r, std::string& err, RunLog& log) {
  std::vector<fs::path> candidates;
  std::error_code ec;
  if (fs::is_directory(where, ec)) {
    for (fs::directory_iterator it(where, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".fdc") candidates.push_back(it->path());
    std::sort(candidates.rbegin(), candidates.rend());
    if (candidates.empty()) {
      err = "--restart " + where + ": the folder holds no checkpoint (*.fdc)";
      return false;
    }
  } else {
    candidates.push_back(where);
  }
  std::string skipped;
  for (const auto& c : candidates) {
    try {
      r.file = read_checkpoint(c.string());
      const fs::path folder = fs::absolute(c).parent_path();
      if (folder.filename() == "checkpoints") r.out_dir = folder.parent_path().string();
      for (std::size_t a = 0, b; (b = skipped.find('\n', a)) != std::string::npos; a = b + 1)
        log.warn(skipped.substr(a, b - a));
      return true;
    } catch (const std::exception& e) {
      if (candidates.size() == 1) {
        err = e.what();
        return false;
      }
      skipped += std::string("fracdem: warning: skipping ") + e.what() + "\n";
    }
  }
  err = "--restart " + where + ": no readable checkpoint:\n" + skipped;
  return false;
}

// The scene (from its file, or the one a checkpoint holds), the session built
// from it and, for --restart, the checkpoint's state put into it. Empty, with
// `status` the exit status, after printing why, when any of it fails.
std::optional<Session> open_session(const Args& a, const Restart& restart, const std::string& scene_name, int& status,
                                    RunLog& log) {
  std::optional<CheckedScene> scene;
  LoadOptions scene_opts;
  scene_opts.set = a.sets;
  scene_opts.seed = a.seed;
  try {
    scene = a.scene.empty() ? CheckedScene::from_text(restart.file.scene_text, scene_name, scene_opts)
                            : CheckedScene::from_file(a.scene, scene_opts);
  } catch (const SceneError& e) {
    const std::size_t n = e.issues().size();
    std::fprintf(stderr, "%s\nfracdem: %zu error%s in %s; nothing was run\n", e.what(), n, n == 1 ? "" : "s",
                 scene_name.c_str());
    status = kExitBadScene;
    return std::nullopt;
  }
  omp_set_num_threads(a.threads);
  std::optional<Session> sim;
  try {
    sim.emplace(*scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\nfracdem: nothing was run\n", e.what());
    status = kExitBadScene;
    return std::nullopt;
  }
  if (!restart.file.path.empty()) {
    try {
      sim->restore(restart.file, a.allow_changes);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fracdem: error: %s\nfracdem: nothing was run\n", e.what());
      status = kExitBadScene;
      return std::nullopt;
    }
    char line[512];
    std::snprintf(line, sizeof line, "fracdem: restarting from %s (step %lld, t = %.6g)", restart.file.path.c_str(),
                  static_cast<long long>(sim->step_count()), sim->time());
    log.say(line, !a.quiet);
  }
  return sim;
}

// What a finished run says on stderr (and as the last lines of run.log), and its exit status.
int report_run(const Args& a, const Session& sim, const RunResult& r, const std::string& scene_name,
               const std::string& out_dir, RunLog& log) {
  const World& w = sim.world();
  char line[4096];
  if (r.status == RunStatus::Failed) {
    std::snprintf(line, sizeof line, "%s: error: %s", scene_name.c_str(), r.stop_reason.c_str());
    log.say(line);
    std::snprintf(line, sizeof line, "fracdem: run stopped; output up to step %lld is in %s",
                  static_cast<long long>(w.step), out_dir.c_str());
    log.say(line);
    return kExitRunFailed;
  }
  std::snprintf(line, sizeof line,
                "fracdem: %s after %lld steps (t = %.6g), %zu broken bonds, %.2f s wall, %.0f steps/s; output in %s",
                r.stop_reason.c_str(), static_cast<long long>(w.step), w.time, w.broken_count(), r.wall_seconds,
                r.wall_seconds > 0 ? w.step / r.wall_seconds : 0.0, out_dir.c_str());
  log.say(line, !a.quiet);
  if (r.status == RunStatus::Interrupted) {
    std::snprintf(line, sizeof line, "fracdem: restart with: fracdem run %s --restart %s/checkpoints",
                  scene_name.c_str(), out_dir.c_str());
    log.say(line, !a.quiet);
    return 128 + (g_signal.load() ? g_signal.load() : SIGINT);  // 130 SIGINT, 143 SIGTERM
  }
  return kExitOk;
}

// check_only: `fracdem check` (SCENE given, no --restart: the parser saw to it).
int cmd_run(const Args& a, bool check_only) {
  // What the run says before its folder is open is kept for run.log.
  RunLog log;
  for (const auto& w : missing_plugin_folders()) log.warn(w);
  // A restart reads its checkpoint first: it may have to supply the scene.
  Restart restart;
  if (!a.restart.empty()) {
    std::string err;
    if (!find_checkpoint(a.restart, restart, err, log)) {
      std::fprintf(stderr, "fracdem: error: %s\nfracdem: nothing was run\n", err.c_str());
      return kExitBadScene;
    }
  }
  const std::string scene_name = a.scene.empty() ? restart.file.scene_file : a.scene;
  int status = kExitOk;
  std::optional<Session> sim = open_session(a, restart, scene_name, status, log);
  if (!sim) return status;
  if (check_only) {
    std::printf("%s: ok (%zu particles)\n", scene_name.c_str(), sim->particles().n);
    return kExitOk;
  }
  // The first neighbour build, the initial forces and the time-step check,
  // before any step runs (and for --dry-run, so the contact count is real).
  try {
    sim->prepare();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\nfracdem: nothing was run\n", scene_name.c_str(), e.what());
    return kExitRunFailed;
  }
  for (const auto& w : sim->warnings()) log.warn(w);
  if (a.dry_run) {
    std::fputs(sim->describe_pipeline().c_str(), stdout);
    return kExitOk;
  }
  RunSettings ro;
  ro.out_dir = !a.out.empty()            ? a.out
               : !restart.out_dir.empty() ? restart.out_dir
                                          : (fs::path("runs") / fs::path(scene_name).stem()).string();
  ro.threads = a.threads;
  ro.quiet = a.quiet;
  ro.profile = a.profile;
  ro.interrupt = &g_interrupt;
  ro.log = &log;
  catch_stop_signals();
  if (!runner::stop_with_parent()) {
    std::fprintf(stderr, "fracdem: error: the ensemble that started this run has ended; nothing was run\n");
    return kExitRunFailed;
  }
  RunResult r;
  try {
    r = sim->run(ro);
  } catch (const std::exception& e) {  // the folder is taken, or a restart cannot continue its files
    std::fprintf(stderr, "%s: error: %s\nfracdem: nothing was run\n", scene_name.c_str(), e.what());
    return kExitRunFailed;
  }
  return report_run(a, *sim, r, scene_name, ro.out_dir, log);
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGPIPE, SIG_IGN);  // a closed pipe is an error on a write, never the end of a run
  // The ensemble parses the same command line itself (it may start MPI first, and only rank 0 speaks).
  if (argc >= 2 && std::strcmp(argv[1], "ensemble") == 0) {
    for (const auto& w : missing_plugin_folders()) std::fprintf(stderr, "%s\n", w.c_str());
    return fracdem::runner::ensemble_main(argc, argv);
  }
  Args a;
  const runner::ParseOutcome parsed = runner::parse_command_line(argc, argv, a);
  std::fputs(parsed.out.c_str(), stdout);
  std::fputs(parsed.err.c_str(), stderr);
  if (a.command == "version") {
    std::printf("fracdem %s (source revision %s, kernel ABI %d)\n", kVersion, source_revision(), kAbiVersion);
    return kExitOk;
  }
  if (parsed.exit_status >= 0) return parsed.exit_status;
  try {
    if (a.command == "run") return cmd_run(a, false);
    if (a.command == "check") return cmd_run(a, true);
    if (a.command == "plugins") {
      for (const auto& w : missing_plugin_folders()) std::fprintf(stderr, "%s\n", w.c_str());
      return cmd_plugins(a);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fracdem: error: %s\n", e.what());
    return kExitRunFailed;
  }
  std::fprintf(stderr, "fracdem: error: unknown command '%s'\n", a.command.c_str());
  return kExitUsage;
}
