// A run folder used as a hostile (or just busy) user would (docs/reliability.md
// "One run per folder", "Pipes and signals"): two runs or two ensembles on one
// folder, checkpoints of an earlier run left in it, a restart that cannot
// continue, a frame name that cannot be written, a closed pipe for the
// progress line, the signals batch systems send, and 64-bit seeds. Each test
// reproduces a defect first seen as a crash, a lost checkpoint or a run.json
// that did not tell the truth.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include "readable_outputs.hpp"

using namespace fracdem::test;

namespace {

const char* const kScene = kPulledBeamLattice;

// Starts `fracdem ARGS...` in the background with stdout and stderr into `log`.
pid_t spawn_logged(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {fracdem_binary()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

int exit_code(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void wait_until(const std::function<bool()>& ready) {
  for (int k = 0; k < 2000 && !ready(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

class HostileUse : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fresh_folder("hostile");
    scene_ = root_ / "scene.yaml";
    std::ofstream(scene_) << kScene;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  // The undisturbed run of the scene (with these --set overrides), once.
  fs::path whole(const std::vector<std::string>& sets = {}) {
    std::string key;
    for (const auto& x : sets) key += x;
    const fs::path out = root_ / ("whole" + std::to_string(std::hash<std::string>{}(key)));
    if (fs::exists(out / "run.json")) return out;
    std::vector<std::string> args = {scene_.string(), "--out", out.string(), "--quiet"};
    for (const auto& s : sets) args.insert(args.end(), {"--set", s});
    std::string log;
    EXPECT_EQ(fracdem_run(args, &log), 0) << log;
    return out;
  }
  fs::path root_, scene_;
};

TEST_F(HostileUse, ASecondRunIntoABusyFolderIsRefusedAtOnceNamingTheHolder) {
  const fs::path out = root_ / "shared";
  // Long enough (about 4 s) to be still running on a loaded machine.
  const pid_t first = spawn_logged({"run", scene_.string(), "--out", out.string(), "--quiet", "--set",
                                    "stop.max_steps=100000"},
                                   root_ / "first.log");
  ASSERT_GT(first, 0);
  wait_until([&] { return fs::exists(out / "run.json"); });
  std::string log;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(fracdem_run({scene_.string(), "--out", out.string(), "--quiet", "--set", "model.ny=8"}, &log), 3) << log;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << "not refused at once";
  EXPECT_NE(log.find("the output folder " + out.string() + " is in use by process " + std::to_string(first)),
            std::string::npos) << log;
  EXPECT_NE(log.find("nothing was run"), std::string::npos) << log;
  EXPECT_EQ(exit_code(first), 0) << read_bytes(root_ / "first.log");
  // The folder holds the first run's files, and only them.
  expect_same_outputs(whole({"stop.max_steps=100000"}), out, "the run that had the folder");
}

TEST_F(HostileUse, ASecondEnsembleOnABusyFolderIsRefused) {
  const fs::path out = root_ / "ensemble";
  const std::vector<std::string> args = {"ensemble", scene_.string(), "--realizations", "2", "--jobs", "1",
                                         "--out",    out.string(),    "--no-plots",      "--quiet"};
  const pid_t first = spawn_logged(args, root_ / "first.log");
  ASSERT_GT(first, 0);
  wait_until([&] { return fs::exists(out / "realization_0000" / "run.json"); });
  std::string log;
  int status = 0;
  std::string cmd = fracdem_binary();
  for (const auto& a : args) {
    cmd += ' ';  // piece by piece: `" " + string` trips a false -Wrestrict of GCC 12
    cmd += shell_quote(a);
  }
  log = run_command(cmd, status);
  EXPECT_EQ(status, 3) << log;
  EXPECT_NE(log.find("is in use by process " + std::to_string(first) + " (fracdem ensemble"), std::string::npos)
      << log;
  EXPECT_EQ(exit_code(first), 0) << read_bytes(root_ / "first.log");
  for (const char* r : {"realization_0000", "realization_0001"})
    EXPECT_NE(read_bytes(out / r / "run.json").find("\"status\": \"completed\""), std::string::npos) << r;
}

// A driver killed with SIGKILL used to leave its realisations running as
// orphans; a resumed ensemble then ran the same realisation twice at once.
TEST_F(HostileUse, RealisationsStopWithACheckpointWhenTheirEnsembleIsKilled) {
  const fs::path out = root_ / "orphans";
  const std::vector<std::string> args = {"ensemble", scene_.string(), "--realizations", "1", "--jobs", "1",
                                         "--out",    out.string(),    "--no-plots",      "--quiet",
                                         "--set",    "stop.max_steps=150000"};
  const pid_t driver = spawn_logged(args, root_ / "driver.log");
  const fs::path run = out / "realization_0000";
  wait_until([&] { return !checkpoints_of(run).empty(); });
  ASSERT_FALSE(checkpoints_of(run).empty()) << read_bytes(root_ / "driver.log");
  ::kill(driver, SIGKILL);
  EXPECT_EQ(exit_code(driver), 128 + SIGKILL);
  // The child sees its parent die, stops like on SIGTERM and says so.
  wait_until([&] { return read_bytes(run / "run.json").find("\"status\": \"running\"") == std::string::npos; });
  EXPECT_NE(read_bytes(run / "run.json").find("\"status\": \"interrupted\""), std::string::npos)
      << read_bytes(run / "run.json").substr(0, 400);
  // The next ensemble continues it from its checkpoint.
  std::string cmd = fracdem_binary();
  for (const auto& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  int status = 0;
  const std::string log = run_command(cmd, status);
  EXPECT_EQ(status, 0) << log;
  EXPECT_NE(read_bytes(out / "realizations.csv").find(",completed,"), std::string::npos)
      << read_bytes(out / "realizations.csv");
}

// Checkpoints of an earlier, larger run in the folder sort after the new run's
// own; the keep-rotation used to delete the new ones, the Ctrl-C one included.
TEST_F(HostileUse, CheckpointsOfAnEarlierRunDoNotDisplaceTheNewRunsOwn) {
  const fs::path out = root_ / "reused";
  std::string log;
  ASSERT_EQ(fracdem_run({scene_.string(), "--out", out.string(), "--quiet"}, &log), 0) << log;
  ASSERT_EQ(checkpoints_of(out).back().filename(), "step_000000040000.fdc");
  const std::vector<std::string> other = {"model.ny=8", "stop.max_steps=20000"};
  const pid_t second = spawn_logged({"run", scene_.string(), "--out", out.string(), "--quiet", "--set", other[0],
                                     "--set", other[1]},
                                    root_ / "second.log");
  wait_until([&] {
    const auto c = checkpoints_of(out);
    return !c.empty() && c.front().filename() == "step_000000001000.fdc";
  });
  ::kill(second, SIGINT);
  EXPECT_EQ(exit_code(second), 130) << read_bytes(root_ / "second.log");
  for (const auto& c : checkpoints_of(out))
    EXPECT_LT(c.filename().string(), "step_000000020000.fdc") << c << " is not this run's";
  std::vector<std::string> args = {scene_.string(), "--out", out.string(), "--quiet", "--restart",
                                   (out / "checkpoints").string()};
  for (const auto& s : other) args.insert(args.end(), {"--set", s});
  ASSERT_EQ(fracdem_run(args, &log), 0) << log;
  expect_same_outputs(whole(other), out, "the interrupted second run, restarted");
}

TEST_F(HostileUse, ARefusedRestartChangesNothing) {
  const fs::path out = root_ / "refused";
  std::string log;
  ASSERT_EQ(fracdem_run({scene_.string(), "--out", out.string(), "--quiet", "--set", "stop.max_steps=5000"}, &log), 0);
  fs::remove(out / "particles_000000002000.vtp");
  std::map<std::string, std::string> before;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file()) before[e.path().string()] = read_bytes(e.path());
  EXPECT_EQ(fracdem_run({"--restart", (out / "checkpoints").string(), "--quiet"}, &log), 3) << log;
  EXPECT_NE(log.find("its frame particles_000000002000.vtp is missing"), std::string::npos) << log;
  EXPECT_NE(log.find("nothing was run"), std::string::npos) << log;
  std::map<std::string, std::string> after;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file()) after[e.path().string()] = read_bytes(e.path());
  for (auto& [file, bytes] : before) {
    if (fs::path(file).filename() == ".fracdem.lock") continue;
    EXPECT_TRUE(after.count(file) && after[file] == bytes) << file << " was changed by the refused restart";
  }
}

TEST_F(HostileUse, AFrameThatCannotBeWrittenFailsTheRun) {
  const fs::path out = root_ / "blocked";
  fs::create_directories(out / "bonds_000000002000.vtp");  // a folder where a frame goes
  std::string log;
  EXPECT_EQ(fracdem_run({scene_.string(), "--out", out.string(), "--quiet", "--set", "stop.max_steps=5000"}, &log), 3);
  EXPECT_NE(log.find("cannot replace " + (out / "bonds_000000002000.vtp").string() + ": Is a directory"),
            std::string::npos) << log;
  const std::string run = read_bytes(out / "run.json");
  EXPECT_NE(run.find("\"status\": \"failed\""), std::string::npos) << run;
  EXPECT_EQ(read_bytes(out / "scene.pvd").find("bonds_000000002000.vtp"), std::string::npos);
  fs::remove(out / "bonds_000000002000.vtp");
  expect_readable_outputs(out, "a frame blocked by a folder");
}

TEST_F(HostileUse, ASceneFileNamedLikeAnOutputInTheFolderIsNotOverwritten) {
  const fs::path out = root_ / "own";
  fs::create_directories(out);
  fs::copy_file(scene_, out / "run.json");
  std::string log;
  EXPECT_EQ(fracdem_run({(out / "run.json").string(), "--out", out.string(), "--quiet"}, &log), 3) << log;
  EXPECT_NE(log.find("lies in the output folder " + out.string() + " under the name of a file the run writes"),
            std::string::npos) << log;
  EXPECT_EQ(read_bytes(out / "run.json"), kScene);
}

// The progress line's pipe closed before the first line: the run goes on
// (SIGPIPE ignored, the line switched off) and completes with all its files.
TEST_F(HostileUse, AClosedPipeForTheProgressLineDoesNotKillTheRun) {
  const fs::path out = root_ / "pipe";
  int status = 0;
  // The reader exits at once: every progress line after the first second meets a closed pipe.
  std::string cmd = "(";
  for (const std::string& piece : {fracdem_binary(), std::string(" run "), shell_quote(scene_.string()),
                                   std::string(" --out "), shell_quote(out.string()),
                                   std::string(" --set integrator.dt=0.005 --set stop.max_steps=80000 2>&1; "
                                               "echo \"exit $?\" > "),
                                   shell_quote((root_ / "status").string()), std::string(") | true")})
    cmd += piece;
  run_command(cmd, status);
  EXPECT_EQ(read_bytes(root_ / "status"), "exit 0\n");
  EXPECT_NE(read_bytes(out / "run.json").find("\"status\": \"completed\""), std::string::npos);
}

TEST_F(HostileUse, BatchSystemSignalsStopTheRunWithACheckpoint) {
  for (int sig : {SIGHUP, SIGUSR1, SIGXCPU}) {
    const fs::path out = root_ / ("signal" + std::to_string(sig));
    const pid_t pid = spawn_logged({"run", scene_.string(), "--out", out.string(), "--quiet"}, root_ / "sig.log");
    wait_until([&] { return !checkpoints_of(out).empty(); });
    ::kill(pid, sig);
    EXPECT_EQ(exit_code(pid), 128 + sig) << "signal " << sig << "\n" << read_bytes(root_ / "sig.log");
    EXPECT_NE(read_bytes(out / "run.json").find("\"status\": \"interrupted\""), std::string::npos) << sig;
    std::string log;
    ASSERT_EQ(fracdem_run({scene_.string(), "--out", out.string(), "--quiet", "--restart",
                           (out / "checkpoints").string()}, &log), 0) << log;
    expect_same_outputs(whole(), out, "restarted after signal " + std::to_string(sig));
  }
}

TEST_F(HostileUse, SeedsAreFull64BitIntegersEverywhere) {
  for (const std::string seed : {"10000000000000000", "18446744073709551615"}) {
    const fs::path out = root_ / ("seed" + seed);
    std::string log;
    ASSERT_EQ(fracdem_run({scene_.string(), "--out", out.string(), "--quiet", "--seed", seed, "--set",
                           "stop.max_steps=2000"}, &log), 0) << log;
    EXPECT_NE(read_bytes(out / "scene.resolved.yaml").find("seed: " + seed + "\n"), std::string::npos);
    // The resolved scene runs again, and a restart reads the scene from the checkpoint.
    EXPECT_EQ(fracdem_run({(out / "scene.resolved.yaml").string(), "--out", (root_ / "again").string(), "--quiet"},
                          &log), 0) << log;
    EXPECT_EQ(read_bytes(root_ / "again" / "observables.csv"), read_bytes(out / "observables.csv")) << seed;
    EXPECT_EQ(fracdem_run({"--restart", (out / "checkpoints").string(), "--quiet"}, &log), 0) << log;
  }
  std::string text = kScene;
  text.replace(text.find("seed: 5"), 7, "seed: 18446744073709551616");
  std::ofstream(root_ / "big_seed.yaml") << text;
  int status = 0;
  const std::string log = run_command(fracdem_binary() + " check " + shell_quote((root_ / "big_seed.yaml").string()),
                                      status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(log.find(":2:7: error: seed: expected a whole number from 0 to 18446744073709551615 (2^64 - 1), found "
                     "18446744073709551616"),
            std::string::npos) << log;
}

}  // namespace
