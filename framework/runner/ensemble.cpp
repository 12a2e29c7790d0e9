// fracdem ensemble: the plan (which realisations, their seeds, folders and
// what is left to run), the scheduler (local child processes, or the MPI work
// queue of ensemble_mpi.hpp), the report (realizations.csv, ensemble.json) and
// the statistics (ensemble_aggregate.hpp) with their plots.
//
// Folder of an ensemble (--out, default runs/<scene>_ensemble):
//   realization_0000/ …   each realisation's own `fracdem run` output
//   logs/realization_0000.log   its stdout and stderr, appended run after run
//   realizations.csv      index, seed, status, exit, steps, wall time, message
//   ensemble.json         what was run and how it went
//   aggregate/            observables.csv, extremes.csv, per_realization.csv, plots/
// With --grid (a sweep, ensemble_sweep.hpp): one such folder per point of the
// grid, OUT/point_0000/ …, and OUT/points.csv and OUT/sweep.csv over them.

#include "ensemble.hpp"

#include <omp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "ensemble_aggregate.hpp"
#include "ensemble_mpi.hpp"
#include "cli.hpp"
#include "ensemble_options.hpp"
#include "ensemble_realization.hpp"
#include "fracdem/folder_lock.hpp"
#include "fracdem/output_file.hpp"
#include "fracdem/session.hpp"
#include "fracdem/version.hpp"

namespace fs = std::filesystem;

namespace fracdem::runner {

namespace {

// Exit statuses (docs/user-guide.md "Exit status").
constexpr int kOk = 0, kUsage = 1, kBadScene = 2, kFailed = 3, kSomeFailed = 4;

std::atomic<int> g_signal{0};
extern "C" void on_ensemble_signal(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);
}

using Clock = std::chrono::steady_clock;


using Options = EnsembleOptions;

class Ensemble {
 public:
  Ensemble(Options o, int rank, int ranks) : o_(std::move(o)), rank_(rank), ranks_(ranks) {}

  // Loads and checks the scene once per realisation's overrides (the loader
  // reports every error before anything runs) and lays out the plan.
  int plan() {
    scene_abs_ = fs::absolute(o_.scene).string();
    out_ = fs::absolute(o_.out.empty() ? fs::path("runs") / (fs::path(o_.scene).stem().string() + "_ensemble")
                                       : fs::path(o_.out));
    // Loads the scene with the given overrides; nullopt (and the errors printed
    // once, by rank 0) if it does not validate.
    auto load = [&](const std::vector<std::string>& sets, const std::string& whose) -> std::optional<CheckedScene> {
      LoadOptions so;
      so.set = sets;
      try {
        return CheckedScene::from_file(o_.scene, so);
      } catch (const SceneError& e) {
        if (rank_ == 0) {
          const std::size_t n = e.issues().size();
          std::fprintf(stderr, "%s\nfracdem: %zu error%s in %s%s; nothing was run\n", e.what(), n, n == 1 ? "" : "s",
                       o_.scene.c_str(), whose.c_str());
        }
        return std::nullopt;
      }
    };
    auto base = load(o_.sets, "");
    if (!base) return kBadScene;
    if (!o_.key.empty() && !key_is_a_column(*base)) return kUsage;
    base_seed_ = base->seed();
    scenes_.emplace(-1, *base);
    // Realisations without overrides of their own differ only in the seed: the one load serves them all.
    for (const auto& [k, own] : o_.realization_sets) {
      std::vector<std::string> sets = o_.sets;
      sets.insert(sets.end(), own.begin(), own.end());
      auto s = load(sets, " with the overrides of realization " + std::to_string(k));
      if (!s) return kBadScene;
      scenes_.emplace(k, *s);
    }
    for (long k = 0; k < o_.realizations; ++k) {
      Realization r;
      r.index = k;
      r.sets = o_.sets;
      if (auto it = o_.realization_sets.find(k); it != o_.realization_sets.end())
        r.sets.insert(r.sets.end(), it->second.begin(), it->second.end());
      realizations_.push_back(std::move(r));
    }
    seed_base_ = o_.seed_base ? *o_.seed_base : base_seed_;
    if (seed_base_ > UINT64_MAX - static_cast<std::uint64_t>(o_.realizations - 1)) {
      if (rank_ == 0)
        std::fprintf(stderr, "fracdem: error: --seed-base %llu: the seeds of %ld realisations pass 2^64 - 1\n",
                     static_cast<unsigned long long>(seed_base_), o_.realizations);
      return kUsage;
    }
    for (auto& r : realizations_) {
      r.seed = seed_base_ + static_cast<std::uint64_t>(r.index);
      char name[40];
      std::snprintf(name, sizeof name, "realization_%04ld", r.index);
      r.dir = out_ / name;
      r.log = out_ / "logs" / (std::string(name) + ".log");
      const auto own = scenes_.find(r.index);
      r.resolved = (own != scenes_.end() ? own->second : scenes_.at(-1)).resolved_yaml(r.seed);
    }
    return kOk;
  }

  const fs::path& out_dir() const { return out_; }

  // --key names a column of observables.csv: known from a session of the
  // scene before anything runs (it used to fail after every realisation ran).
  bool key_is_a_column(const CheckedScene& scene) const {
    std::vector<std::string> names;
    try {
      names = Session(scene).observable_names();
    } catch (const std::exception& e) {
      if (rank_ == 0) std::fprintf(stderr, "fracdem: error: %s\nfracdem: nothing was run\n", e.what());
      return false;
    }
    if (std::find(names.begin(), names.end(), o_.key) != names.end()) return true;
    std::string columns;
    for (const auto& n : names) (columns += columns.empty() ? "" : ", ") += n;
    if (rank_ == 0)
      std::fprintf(stderr, "fracdem: error: --key %s: observables.csv of %s has no such column; it has: %s\n",
                   o_.key.c_str(), o_.scene.c_str(), columns.c_str());
    return false;
  }

  int run_coordinator() {
    std::error_code ec;
    fs::create_directories(out_ / "logs", ec);
    if (ec) {
      std::fprintf(stderr, "fracdem: error: cannot create %s: %s\n", (out_ / "logs").c_str(), ec.message().c_str());
      return kFailed;
    }
    std::deque<long> queue;  // realisations still to hand out, in index order
    long earlier = 0, resumed = 0;
    for (auto& r : realizations_) {
      decide(r);
      if (r.action == Realization::Action::Skip) ++earlier;
      else queue.push_back(r.index), resumed += r.action == Realization::Action::Restart;
    }
    jobs_ = o_.jobs > 0 ? o_.jobs
                        : ranks_ > 1 ? 1
                                     : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / o_.threads);
    started_ = now_utc();
    if (!o_.quiet) {
      std::fprintf(stderr, "ensemble: %ld realisations of %s (seeds %llu to %llu) in %s\n", o_.realizations,
                   o_.scene.c_str(), static_cast<unsigned long long>(seed_base_),
                   static_cast<unsigned long long>(seed_base_ + o_.realizations - 1), out_.c_str());
      std::fprintf(stderr, "ensemble: %ld finished earlier, %ld to continue from their checkpoints, %zu to run from the "
                   "start; %d rank%s × %d job%s × %d thread%s\n", earlier, resumed, queue.size() - resumed, ranks_,
                   ranks_ == 1 ? "" : "s", jobs_, jobs_ == 1 ? "" : "s", o_.threads, o_.threads == 1 ? "" : "s");
    }
    write_report();
    const auto t0 = Clock::now();

    std::map<pid_t, std::pair<long, Clock::time_point>> children;
    int remote_alive = ranks_ - 1;
    bool stopping = false;
    auto next = [&]() -> long {
      if (stopping || queue.empty()) return -1;
      const long k = queue.front();
      queue.pop_front();
      realizations_[k].status = "running";
      return k;
    };
    for (;;) {
      if (g_signal.load() && !stopping) {
        stopping = true;
        // Each child runs in its own process group, so the terminal's Ctrl-C
        // reached only this process: pass it on once, and every realisation
        // writes a checkpoint and stops (a second signal would kill it outright).
        for (auto& [pid, _] : children) ::kill(pid, g_signal.load());
        if (!o_.quiet)
          std::fprintf(stderr, "ensemble: interrupted; the running realisations write a checkpoint and stop\n");
      }
      while (static_cast<int>(children.size()) < jobs_) {
        const long k = next();
        if (k < 0) break;
        std::string err;
        const pid_t pid = start(realizations_[k], err);
        if (pid < 0) {
          finish(k, ChildExit{true, 127, 0}, 0, err);
          continue;
        }
        children[pid] = {k, Clock::now()};
      }
      bool progressed = false;
      // Reap local children without blocking: a signal that came just before a
      // blocking waitpid would wait for a child's end to be seen.
      while (!children.empty()) {
        int st = 0;
        const pid_t p = ::waitpid(-1, &st, WNOHANG);
        if (p <= 0) break;
        auto it = children.find(p);
        if (it == children.end()) continue;
        const auto [k, t] = it->second;
        children.erase(it);
        finish(k, decode_wait_status(st), std::chrono::duration<double>(Clock::now() - t).count(), "");
        progressed = true;
      }
      if (remote_alive > 0) {
        QueueMessage m;
        int from = 0;
        while (mpi_poll(m, from)) {
          progressed = true;
          if (m.kind == QueueMessage::ResultAndAsk || m.kind == QueueMessage::Result)
            finish(m.index, ChildExit{m.exited != 0, static_cast<int>(m.code), static_cast<int>(m.signal)},
                   m.wall_ms / 1000.0, "", from);
          if (m.kind == QueueMessage::Bye) --remote_alive;
          if (m.kind == QueueMessage::Ask || m.kind == QueueMessage::ResultAndAsk) {
            QueueMessage reply;
            reply.index = next();
            reply.kind = reply.index < 0 ? QueueMessage::NoMoreWork : QueueMessage::Work;
            if (reply.index >= 0) reply.restart = realizations_[reply.index].action == Realization::Action::Restart;
            mpi_send(from, reply);
          }
        }
      }
      if ((queue.empty() || stopping) && children.empty() && remote_alive == 0) break;
      // 2 ms: answers another rank at once and costs nothing next to a realisation.
      if (!progressed) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    wall_ = std::chrono::duration<double>(Clock::now() - t0).count();
    write_report();
    aggregate();
    write_report();
    return summary();
  }

  // Ranks > 0: ask rank 0 for work while a job slot is free, run it, report.
  int run_worker() {
    jobs_ = o_.jobs > 0 ? o_.jobs : 1;
    std::map<pid_t, std::pair<long, Clock::time_point>> children;
    bool more = true, forwarded = false;
    auto take = [&](const QueueMessage& ask) {
      mpi_send(0, ask);
      const QueueMessage w = mpi_receive_from_coordinator();
      if (w.kind != QueueMessage::Work) {
        more = false;
        return;
      }
      Realization& r = realizations_[w.index];
      r.action = w.restart ? Realization::Action::Restart : Realization::Action::Run;
      std::string err;
      const pid_t pid = start(r, err);
      if (pid < 0) {
        std::fprintf(stderr, "fracdem: error: rank %d: %s\n", rank_, err.c_str());
        QueueMessage res;
        res.kind = QueueMessage::Result, res.index = w.index, res.exited = 1, res.code = 127;
        mpi_send(0, res);
        return;
      }
      children[pid] = {w.index, Clock::now()};
    };
    for (int s = 0; s < jobs_ && more; ++s) take(QueueMessage{});
    while (!children.empty()) {
      if (g_signal.load() && !forwarded) {
        forwarded = true;
        for (auto& [pid, _] : children) ::kill(pid, g_signal.load());
      }
      int st = 0;
      const pid_t p = ::waitpid(-1, &st, WNOHANG);
      if (p < 0) break;
      if (p == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      auto it = children.find(p);
      if (it == children.end()) continue;
      const auto e = decode_wait_status(st);
      QueueMessage res;
      res.index = it->second.first;
      res.exited = e.exited, res.code = e.code, res.signal = e.signal;
      res.wall_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - it->second.second).count();
      children.erase(it);
      if (more && !g_signal.load()) {
        res.kind = QueueMessage::ResultAndAsk;
        take(res);
      } else {
        res.kind = QueueMessage::Result;
        mpi_send(0, res);
      }
    }
    QueueMessage bye;
    bye.kind = QueueMessage::Bye;
    mpi_send(0, bye);
    return kOk;
  }

 private:
  pid_t start(Realization& r, std::string& err) {
    std::vector<std::string> argv = {exe_, "run", scene_abs_, "--out", r.dir.string(), "--seed", std::to_string(r.seed),
                                     "--threads", std::to_string(o_.threads), "--quiet"};
    for (const auto& s : r.sets) argv.insert(argv.end(), {"--set", s});
    const bool restart = r.action == Realization::Action::Restart;
    if (restart) argv.insert(argv.end(), {"--restart", (r.dir / "checkpoints").string()});
    else remove_checkpoints(r.dir);  // of an earlier scene: a later --restart must not find them
    {
      std::ofstream log(r.log, std::ios::app);
      log << "== fracdem ensemble, " << now_utc() << ": realization " << r.index << ", seed " << r.seed
          << (restart ? ", continued from its checkpoints" : "") << " (rank " << rank_ << ")\n";
    }
    return spawn_logged(argv, r.log.string(), err);
  }

  void finish(long k, const ChildExit& e, double wall, const std::string& spawn_error, int rank = 0) {
    Realization& r = realizations_[k];
    r.wall = wall;
    r.exit = e.exited ? std::to_string(e.code) : "signal " + std::to_string(e.signal);
    if (const auto steps = read_run_json(r.dir / "run.json").steps) r.steps = *steps;
    // 130 and 143: the run caught SIGINT or SIGTERM and wrote a checkpoint (a rerun continues it).
    if (e.exited && e.code == 0) r.status = "completed", r.message = "";
    else if (e.exited && (e.code == 130 || e.code == 143)) r.status = "interrupted", r.message = "checkpoint written";
    else {
      r.status = "failed";
      r.message = !spawn_error.empty() ? spawn_error : failure_line(r.log);
    }
    if (r.status != "completed") r.message = e.describe() + (r.message.empty() ? "" : ": " + r.message);
    if (!o_.quiet) {
      long done = 0, failed = 0;
      for (const auto& x : realizations_) done += x.status == "completed", failed += x.status == "failed";
      std::fprintf(stderr, "ensemble: realization %ld (seed %llu%s) %s after %.1f s%s%s [%ld of %ld completed, %ld failed]\n",
                   k, static_cast<unsigned long long>(r.seed), rank ? (", rank " + std::to_string(rank)).c_str() : "",
                   r.status.c_str(), wall, r.message.empty() ? "" : ": ", r.message.c_str(), done, o_.realizations,
                   failed);
    }
    write_report();
  }

  void write_report() {
    std::ostringstream csv;
    csv << "realization,seed,status,exit,steps,wall_seconds,folder,message\n";
    for (const auto& r : realizations_) {
      char wall[32];
      std::snprintf(wall, sizeof wall, "%.3f", r.wall);
      csv << r.index << ',' << r.seed << ',' << r.status << ',' << r.exit << ',' << (r.steps >= 0 ? std::to_string(r.steps) : "")
          << ',' << (r.status == "pending" || r.status == "running" ? "" : wall) << ','
          << fs::relative(r.dir, out_).string() << ',' << csv_quoted(r.message) << '\n';
    }
    write_file_atomic((out_ / "realizations.csv").string(), csv.str());

    nlohmann::ordered_json js;
    js["fracdem_version"] = kVersion;
    js["scene_file"] = o_.scene;
    js["realizations"] = o_.realizations;
    js["seed_base"] = seed_base_;
    js["set"] = o_.sets;
    nlohmann::ordered_json per = nlohmann::ordered_json::object();
    for (const auto& [k, v] : o_.realization_sets) per[std::to_string(k)] = v;
    js["set_realization"] = per;
    long done = 0, failed = 0, interrupted = 0, earlier = 0;
    for (const auto& r : realizations_) {
      done += r.status == "completed", failed += r.status == "failed", interrupted += r.status == "interrupted";
      earlier += r.earlier;
    }
    js["ranks"] = ranks_;
    js["jobs_per_rank"] = jobs_;
    js["threads_per_realization"] = o_.threads;
    js["started"] = started_;
    js["wall_seconds"] = wall_;
    js["completed"] = done;
    js["completed_earlier"] = earlier;
    js["failed"] = failed;
    js["interrupted"] = interrupted;
    if (!agg_key_.empty()) js["aggregate"] = {{"key", agg_key_}, {"realizations", agg_n_}};
    write_file_atomic((out_ / "ensemble.json").string(),
                      js.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
  }

  void aggregate() {
    std::error_code ec;
    fs::remove_all(out_ / "aggregate", ec);  // an earlier invocation's statistics are not of these realisations
    std::vector<RealizationData> data;
    for (const auto& r : realizations_) {
      if (r.status != "completed") continue;
      try {
        RealizationData d = read_observables((r.dir / "observables.csv").string());
        d.index = static_cast<int>(r.index);
        d.seed = r.seed;
        data.push_back(std::move(d));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ensemble: warning: realization %ld left out of the aggregate: %s\n", r.index, e.what());
      }
    }
    if (data.empty()) {
      std::fprintf(stderr, "ensemble: no completed realisation with an observables.csv: no aggregate written\n");
      return;
    }
    try {
      const AggregateSummary s = write_aggregate(data, (out_ / "aggregate").string(), o_.key);
      for (const auto& w : s.warnings) std::fprintf(stderr, "ensemble: warning: %s\n", w.c_str());
      agg_key_ = s.key;
      agg_n_ = static_cast<long>(s.realizations);
      if (!o_.quiet)
        std::fprintf(stderr, "ensemble: aggregate of %zu realisations at %zu values of %s in %s\n", s.realizations,
                     s.keys, s.key.c_str(), (out_ / "aggregate").c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ensemble: error: %s\n", e.what());
      agg_failed_ = true;
      return;
    }
    if (o_.plots) plot();
  }

  // The band plots come from a Python script next to the binary
  // (share/fracdem/plot_ensemble.py); without matplotlib the CSV stays and a
  // warning says how to make them later.
  void plot() {
    const fs::path bin = fs::path(exe_).parent_path();
    const fs::path script = bin.parent_path() / "share" / "fracdem" / "plot_ensemble.py";
    const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    if (!fs::exists(script)) {
      std::fprintf(stderr, "ensemble: warning: %s not found; no plots\n", script.c_str());
      return;
    }
    std::string err;
    const std::string log = (out_ / "logs" / "plots.log").string();
    std::vector<std::string> argv = {python, script.string(), out_.string()};
    if (python == "python3") argv.insert(argv.begin(), "/usr/bin/env");
    const pid_t pid = spawn_logged(argv, log, err);
    int st = 0;
    if (pid < 0 || ::waitpid(pid, &st, 0) < 0 || !WIFEXITED(st) || WEXITSTATUS(st) != 0) {
      std::fprintf(stderr, "ensemble: warning: no plots (%s); the statistics are in aggregate/*.csv\n",
                   pid < 0 ? err.c_str() : ("see " + log).c_str());
      return;
    }
    if (!o_.quiet) std::fprintf(stderr, "ensemble: plots in %s\n", (out_ / "aggregate" / "plots").c_str());
  }

  int summary() const {
    long done = 0, earlier = 0, interrupted = 0;
    std::vector<long> failed;
    for (const auto& r : realizations_) {
      done += r.status == "completed", earlier += r.earlier, interrupted += r.status == "interrupted";
      if (r.status == "failed") failed.push_back(r.index);
    }
    if (!o_.quiet || !failed.empty()) {
      std::string list;
      for (std::size_t k = 0; k < failed.size() && k < 20; ++k) list += (k ? ", " : "") + std::to_string(failed[k]);
      if (failed.size() > 20) list += ", …";
      std::fprintf(stderr, "ensemble: %ld of %ld realisations completed (%ld earlier) in %.1f s%s%s; report in %s\n",
                   done, o_.realizations, earlier, wall_, failed.empty() ? "" : "; failed: ", list.c_str(),
                   (out_ / "realizations.csv").c_str());
      if (interrupted || g_signal.load())
        std::fprintf(stderr, "ensemble: interrupted; the same command continues the ensemble\n");
    }
    if (g_signal.load()) return 128 + g_signal.load();
    if (!failed.empty()) return kSomeFailed;
    if (agg_failed_) return kFailed;
    return kOk;
  }

 public:
  std::string exe_;

 private:
  Options o_;
  int rank_ = 0, ranks_ = 1, jobs_ = 1;
  std::string scene_abs_, started_, agg_key_;
  fs::path out_;
  std::vector<Realization> realizations_;
  std::map<long, CheckedScene> scenes_;  // -1: the base scene; k: realisation k's own overrides
  std::uint64_t base_seed_ = 1, seed_base_ = 1;
  bool agg_failed_ = false;
  long agg_n_ = 0;
  double wall_ = 0;
};

}  // namespace

std::string join_sets(const std::vector<std::string>& sets) {
  std::string s;
  for (const auto& x : sets) s += (s.empty() ? "" : " ") + x;
  return s;
}

// The output folder of a sweep (or of the one ensemble without --grid).
fs::path sweep_folder(const Options& o) {
  return fs::absolute(o.out.empty() ? fs::path("runs") / (fs::path(o.scene).stem().string() +
                                                          (o.grid.empty() ? "_ensemble" : "_sweep"))
                                    : fs::path(o.out));
}

// One ensemble, or one per point of the grid, each planned: every point's scene
// is checked before anything runs. kOk, or the status to exit with.
int plan_points(const Options& o, const std::vector<GridPoint>& points, const std::string& exe, int rank, int ranks,
                std::vector<std::unique_ptr<Ensemble>>& ensembles) {
  for (const GridPoint& p : points) {
    Options po = o;
    if (!o.grid.empty()) {
      po.out = (sweep_folder(o) / p.folder).string();
      po.sets.insert(po.sets.end(), p.sets.begin(), p.sets.end());
    }
    auto e = std::make_unique<Ensemble>(po, rank, ranks);
    e->exe_ = exe;
    int status = kOk;
    try {
      status = e->plan();
    } catch (const std::exception& ex) {
      if (rank == 0) std::fprintf(stderr, "fracdem: error: %s\nfracdem: nothing was run\n", ex.what());
      status = kBadScene;
    }
    if (status != kOk) {
      if (rank == 0 && !o.grid.empty())
        std::fprintf(stderr, "fracdem: (grid point %ld: %s)\n", p.index, join_sets(p.sets).c_str());
      return status;
    }
    ensembles.push_back(std::move(e));
  }
  return kOk;
}

// Runs the planned ensembles in order (an interrupt stops after the one it hit:
// the same command resumes), then the sweep's tables. The status to exit with.
int run_points(const Options& o, const std::vector<GridPoint>& points,
               const std::vector<std::unique_ptr<Ensemble>>& ensembles, int rank) {
  // One ensemble (or sweep) per folder at a time: a second one would run the
  // same realisations in the same folders and mix their files.
  FolderLock lock;
  if (rank == 0) {
    try {
      lock = FolderLock::acquire((o.grid.empty() ? ensembles.at(0)->out_dir() : sweep_folder(o)).string(), "ensemble");
    } catch (const std::exception& ex) {
      std::fprintf(stderr, "fracdem: error: %s\nfracdem: nothing was run\n", ex.what());
      return kFailed;
    }
  }
  int status = kOk;
  for (std::size_t k = 0; k < ensembles.size(); ++k) {
    if (rank == 0 && !o.grid.empty() && !o.quiet)
      std::fprintf(stderr, "sweep: point %zu of %zu: %s\n", k + 1, ensembles.size(), join_sets(points[k].sets).c_str());
    int s = kOk;
    try {
      s = rank == 0 ? ensembles[k]->run_coordinator() : ensembles[k]->run_worker();
    } catch (const std::exception& ex) {
      std::fprintf(stderr, "fracdem: error: ensemble: %s\n", ex.what());
      s = kFailed;
    }
    if (s != kOk && (status == kOk || s == kFailed)) status = s;  // a failed point outweighs failed runs
    if (g_signal.load()) break;
  }
  if (rank == 0 && !o.grid.empty()) {
    const fs::path out = sweep_folder(o);
    fs::create_directories(out);
    write_sweep_tables(out, o.grid, points);
    if (!o.quiet) std::fprintf(stderr, "sweep: %s/sweep.csv\n", out.c_str());
  }
  return status;
}

int ensemble_main(int argc, char** argv) {
  const bool mpi = launched_by_mpi();
  int rank = 0, ranks = 1;
  if (mpi) {
    if (!mpi_built()) {
      std::fprintf(stderr,
                   "fracdem: error: started by an MPI launcher, but this fracdem was built without MPI "
                   "(install libopenmpi-dev and rebuild), or run the ensemble without mpirun\n");
      return kUsage;
    }
    mpi_start(&argc, &argv, rank, ranks);
  }
  auto done = [&](int status) {
    if (mpi) mpi_stop();
    return status;
  };
  CommandLine c;
  const ParseOutcome parsed = parse_command_line(argc, argv, c);
  if (parsed.exit_status >= 0) {
    if (rank == 0) std::fputs(parsed.out.c_str(), stdout), std::fputs(parsed.err.c_str(), stderr);
    return done(parsed.exit_status);
  }
  const Options& o = c.ensemble;
  omp_set_num_threads(1);  // the driver computes nothing; its children take --threads
  const std::string exe = self_executable();
  if (exe.empty()) {
    std::fprintf(stderr, "fracdem: error: cannot find the fracdem executable (/proc/self/exe)\n");
    return done(kFailed);
  }
  const std::vector<GridPoint> points = grid_points(o.grid);
  std::vector<std::unique_ptr<Ensemble>> ensembles;
  if (const int status = plan_points(o, points, exe, rank, ranks, ensembles); status != kOk) return done(status);
  struct sigaction sa {};
  sa.sa_handler = on_ensemble_signal;  // the scheduler loops see g_signal within a few milliseconds
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGUSR1, SIGXCPU}) sigaction(sig, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);  // a closed terminal or pipe must not end the ensemble
  return done(run_points(o, points, ensembles, rank));
}

}  // namespace fracdem::runner
