// Interrupted runs (docs/reliability.md). SIGINT and SIGTERM finish the step,
// write a checkpoint and the final output, and exit with 128 + the signal; a
// restart from that checkpoint ends with the files of the run that was never
// interrupted. A second signal ends the run at once. SIGKILL at random moments
// (a bounded, seeded set of trials) always leaves a readable newest checkpoint
// and readable outputs: whole CSV rows, a .pvd listing only complete frames.

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <random>
#include <thread>

#include "checkpoint_file.hpp"
#include "readable_outputs.hpp"
#include "run_files.hpp"

using namespace fracdem::test;

namespace {

const char* const kScene = kPulledBeamLattice;

struct Child {
  pid_t pid = -1;
};

Child spawn(const fs::path& scene, const fs::path& out, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args = {fracdem_binary(), "run", scene.string(), "--out", out.string(), "--quiet"};
  args.insert(args.end(), more.begin(), more.end());
  return Child{spawn_silent(std::move(args))};
}

int wait_for(const Child& c) {
  int status = 0;
  waitpid(c.pid, &status, 0);
  return status;
}

// Waits until the run has written its first checkpoint (or gives up after 20 s).
void wait_for_checkpoint(const fs::path& out) {
  for (int k = 0; k < 2000 && checkpoints_of(out).empty(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

class Interrupts : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fresh_folder("interrupts");
    std::ofstream(root_ / "scene.yaml") << kScene;
    if (!fs::exists(root_ / "whole" / "observables.csv")) {
      std::string out;
      ASSERT_EQ(fracdem_run({(root_ / "scene.yaml").string(), "--out", (root_ / "whole").string(), "--quiet"}, &out), 0)
          << out;
    }
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  // Interrupted with `sig` once the first checkpoint exists; returns the wait status.
  int interrupt(const fs::path& out, int sig, int times = 1) {
    const Child c = spawn(root_ / "scene.yaml", out);
    EXPECT_GT(c.pid, 0);
    wait_for_checkpoint(out);
    for (int k = 0; k < times; ++k) ::kill(c.pid, sig);
    return wait_for(c);
  }
  void expect_restart_completes_the_run(const fs::path& out, const std::string& what) {
    std::string log;
    ASSERT_EQ(fracdem_run({(root_ / "scene.yaml").string(), "--out", out.string(), "--quiet", "--restart",
                           (out / "checkpoints").string()}, &log), 0) << what << "\n" << log;
    expect_same_outputs(root_ / "whole", out, what);
  }
  fs::path root_;
};

TEST_F(Interrupts, SigintAndSigtermCheckpointAndExitWith128PlusTheSignal) {
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path out = root_ / ("sig" + std::to_string(sig));
    const int status = interrupt(out, sig);
    ASSERT_TRUE(WIFEXITED(status)) << "signal " << sig << ": the run did not exit by itself";
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    // The checkpoint of the step it stopped at, and the final row of that step.
    const auto cks = checkpoints_of(out);
    ASSERT_FALSE(cks.empty());
    fracdem::CheckpointReader r(fracdem::read_checkpoint_file(cks.back().string()), cks.back().string());
    const auto step = r.scalar<std::int64_t>("meta/step");
    EXPECT_LT(step, 40000) << "the run was not interrupted before its end";
    const std::string csv = read_bytes(out / "observables.csv");
    const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
    EXPECT_EQ(last.substr(last.find(',') + 1, last.find(',', last.find(',') + 1) - last.find(',') - 1),
              std::to_string(step)) << last;
    expect_readable_outputs(out, "after signal " + std::to_string(sig));
    expect_restart_completes_the_run(out, "restarted after signal " + std::to_string(sig));
  }
}

TEST_F(Interrupts, ASecondSignalEndsTheRunAtOnceAndTheFilesStayReadable) {
  const fs::path out = root_ / "twice";
  const int status = interrupt(out, SIGINT, 2);
  EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 130));
  expect_readable_outputs(out, "after two signals", /*killed=*/true);
  ASSERT_FALSE(checkpoints_of(out).empty());
  EXPECT_NO_THROW(fracdem::read_checkpoint_file(checkpoints_of(out).back().string()));
  expect_restart_completes_the_run(out, "restarted after two signals");
}

TEST_F(Interrupts, SigkillAtRandomMomentsLeavesAReadableCheckpointAndOutputs) {
  std::mt19937 rng(20261213);  // seeded: the same moments every run of the test
  std::uniform_int_distribution<int> delay_ms(0, 400);  // the run takes about 1.3 s
  int killed = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const fs::path out = root_ / ("kill" + std::to_string(trial));
    const Child c = spawn(root_ / "scene.yaml", out);
    ASSERT_GT(c.pid, 0);
    wait_for_checkpoint(out);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ::kill(c.pid, SIGKILL);
    const int status = wait_for(c);
    const std::string what = "kill trial " + std::to_string(trial);
    if (WIFEXITED(status)) continue;  // it finished first: nothing to check
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << what;
    ++killed;
    const auto cks = checkpoints_of(out);
    ASSERT_FALSE(cks.empty()) << what;
    EXPECT_NO_THROW(fracdem::read_checkpoint_file(cks.back().string())) << what << ": the newest checkpoint";
    expect_readable_outputs(out, what, /*killed=*/true);
    expect_restart_completes_the_run(out, what + ", restarted");
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      EXPECT_NE(e.path().extension(), ".tmp") << what << ": the restart left " << e.path();
    }
  }
  EXPECT_GE(killed, 3) << "the runs ended before the kills: the test checked nothing";
}

}  // namespace
