// fracdem ensemble end to end (docs/user-guide.md "Ensembles"), on a small
// transverse ply (30 x 4 fibres, about 1 s a realisation):
//  - 4 realisations on 2 local jobs and under `mpirun -np 2` write the same
//    statistics byte for byte, and the statistics are those of the realisations;
//  - a realisation given a time step far past the stability limit fails, is
//    reported with its error, and the other three finish and are aggregated;
//  - the same command again skips the finished ones; with the bad override
//    gone it runs only the failed one, and the statistics equal the clean run's;
//  - an ensemble interrupted by SIGINT continues from its checkpoints and ends
//    with the statistics of the ensemble that never stopped;
//  - a changed scene reruns only the realisations it changes, a larger N adds some;
//  - bad options and bad scenes are refused before anything runs;
//  - the band plots are drawn (matplotlib from scripts/install-deps).

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <fstream>
#include <sstream>
#include <thread>

#include "harness.hpp"

using namespace fracdem::test;
namespace fs = std::filesystem;

namespace {

const std::string kSmall = "--set model.nx=30 --set model.ny=4";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("fracdem_ensemble_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

std::string scene() { return source_dir() + "/scenes/transverse_ply_small.yaml"; }

// `fracdem ensemble SCENE ARGS` with its output (stdout and stderr) and exit status.
std::string ensemble(const std::string& args, int& status, const std::string& launcher = "") {
  return run_command(launcher + fracdem_binary() + " ensemble " + scene() + " " + args, status);
}

// realizations.csv as rows of cells (the message, quoted, is the last cell).
std::vector<std::vector<std::string>> report(const fs::path& dir) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(dir / "realizations.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    for (int k = 0; k < 7 && std::getline(ls, cell, ','); ++k) cells.push_back(cell);
    std::string rest;
    std::getline(ls, rest);
    cells.push_back(rest);
    rows.push_back(cells);
  }
  return rows;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

void expect_same_statistics(const fs::path& a, const fs::path& b, const std::string& what) {
  for (const char* f : {"observables.csv", "extremes.csv", "per_realization.csv"}) {
    const std::string x = read_file(a / "aggregate" / f), y = read_file(b / "aggregate" / f);
    EXPECT_FALSE(x.empty()) << a / "aggregate" / f;
    EXPECT_TRUE(x == y) << what << ": aggregate/" << f << " differs";
  }
}

// The ensemble of 4 on 2 local jobs, run once for the tests that compare with it.
const fs::path& local_four() {
  static const fs::path dir = [] {
    const fs::path d = scratch("local");
    int st = 0;
    const std::string out = ensemble(kSmall + " --realizations 4 --jobs 2 --no-plots --out " + d.string(), st);
    EXPECT_EQ(st, 0) << out;
    return d;
  }();
  return dir;
}

}  // namespace

TEST(Ensemble, StatisticsAreThoseOfTheRealisations) {
  const fs::path& d = local_four();
  const auto rows = report(d);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][0], std::to_string(k));
    EXPECT_EQ(rows[k][1], std::to_string(k + 1)) << "seeds run from the scene's seed (1) up";
    EXPECT_EQ(rows[k][2], "completed");
  }
  // Recompute mean and spread of the stress at every load step from the four observables.csv.
  std::vector<Table> runs;
  for (int k = 0; k < 4; ++k) runs.push_back(read_csv((d / ("realization_000" + std::to_string(k)) / "observables.csv").string()));
  const Table agg = read_csv((d / "aggregate" / "observables.csv").string());
  auto col = [](const Table& t, const std::string& n) {
    for (std::size_t c = 0; c < t.names.size(); ++c)
      if (t.names[c] == n) return c;
    ADD_FAILURE() << "no column " << n;
    return std::size_t{0};
  };
  ASSERT_EQ(agg.names[0], "load_step");
  const std::size_t ls = col(runs[0], "load_step"), st = col(runs[0], "stress");
  const std::size_t n = col(agg, "n"), mean = col(agg, "stress_mean"), sd = col(agg, "stress_std");
  double largest_spread = 0;
  std::size_t checked = 0;
  for (const auto& row : agg.rows) {
    std::vector<double> v;
    for (const auto& r : runs)
      for (const auto& rr : r.rows)
        if (rr[ls] == row[0]) v.push_back(rr[st]);
    ASSERT_EQ(static_cast<double>(v.size()), row[n]) << "realisations at load step " << row[0];
    double m = 0, ss = 0;
    for (double x : v) m += x;
    m /= v.size();
    for (double x : v) ss += (x - m) * (x - m);
    const double s = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0;
    // The aggregate prints 12 significant digits, like observables.csv.
    EXPECT_NEAR(row[mean], m, 1e-11 * std::max(1e-3, std::fabs(m))) << "load step " << row[0];
    EXPECT_NEAR(row[sd], s, 1e-11 * std::max(1e-3, s) + 1e-15) << "load step " << row[0];
    largest_spread = std::max(largest_spread, s);
    ++checked;
  }
  EXPECT_GT(checked, 100u);
  EXPECT_EQ(agg.rows.front()[n], 4);
  // Different seeds, different disorder: the realisations must not all be one.
  EXPECT_GT(largest_spread, 1e-4);
}

TEST(Ensemble, MpirunWithTwoRanksWritesTheStatisticsOfTheLocalRun) {
#ifndef FRACDEM_HAVE_MPI
  GTEST_SKIP() << "this build has no MPI (libopenmpi-dev missing at configure time)";
#else
  int st = 0;
  run_command("command -v mpirun", st);
  ASSERT_EQ(st, 0) << "mpirun not found: scripts/install-deps installs openmpi-bin";
  const fs::path d = scratch("mpi");
  // As root Open MPI wants its two allow-run-as-root settings; shared memory
  // without the cross-memory attach containers often forbid.
  const std::string launcher =
      "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun -np 2 ";
  const std::string out = ensemble(kSmall + " --realizations 4 --no-plots --out " + d.string(), st, launcher);
  ASSERT_EQ(st, 0) << out;
  EXPECT_EQ(nlohmann::json::parse(read_file(d / "ensemble.json")).at("ranks"), 2);
  int by_rank1 = 0;
  for (int k = 0; k < 4; ++k) by_rank1 += count(read_file(d / "logs" / ("realization_000" + std::to_string(k) + ".log")), "(rank 1)");
  EXPECT_GE(by_rank1, 1) << "rank 1 ran no realisation:\n" << out;
  expect_same_statistics(local_four(), d, "mpirun -np 2 against 2 local jobs");
  if (!HasFailure()) fs::remove_all(d);
#endif
}

// A sweep of two grid points (ensemble_sweep.hpp) under mpirun -np 2 writes, for
// each point, the statistics of the same point run locally, and one sweep.csv
// row per run; a point's ranks stay in step with the coordinator point by point.
TEST(Ensemble, AGridSweepUnderMpirunEqualsTheLocalSweep) {
#ifndef FRACDEM_HAVE_MPI
  GTEST_SKIP() << "this build has no MPI (libopenmpi-dev missing at configure time)";
#else
  const fs::path local = scratch("grid_local"), mpi = scratch("grid_mpi");
  const std::string grid = kSmall + " --realizations 2 --no-plots --grid 'bonds[0].k=1.0,1.5' --out ";
  int st = 0;
  std::string out = ensemble(grid + local.string() + " --jobs 2", st);
  ASSERT_EQ(st, 0) << out;
  const std::string launcher =
      "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun -np 2 ";
  out = ensemble(grid + mpi.string(), st, launcher);
  ASSERT_EQ(st, 0) << out;
  for (const char* point : {"point_0000", "point_0001"})
    expect_same_statistics(local / point, mpi / point, std::string("mpirun -np 2 against 2 local jobs, ") + point);
  EXPECT_EQ(read_file(local / "points.csv"), read_file(mpi / "points.csv"));
  const std::string table = read_file(mpi / "sweep.csv");
  EXPECT_EQ(count(table, ",completed,"), 4) << table;
  EXPECT_EQ(table.rfind("point,bonds[0].k,realization,seed,status,", 0), 0u) << table;
  if (!HasFailure()) fs::remove_all(local), fs::remove_all(mpi);
#endif
}

TEST(Ensemble, AFailedRealisationIsReportedTheOthersFinishAndARerunResumes) {
  const fs::path d = scratch("failing");
  const std::string base = kSmall + " --realizations 4 --jobs 2 --no-plots --out " + d.string();
  const std::string bad = base + " --set-realization 2:integrator.dt=5";  // 6 times Verlet's critical step
  int st = 0;
  std::string out = ensemble(bad, st);
  EXPECT_EQ(st, 4) << out;
  auto rows = report(d);
  ASSERT_EQ(rows.size(), 4u);
  for (int k : {0, 1, 3}) EXPECT_EQ(rows[k][2], "completed") << k;
  EXPECT_EQ(rows[2][2], "failed");
  EXPECT_EQ(rows[2][3], "3");
  EXPECT_NE(rows[2][7].find("the motion ran away"), std::string::npos) << rows[2][7];
  EXPECT_NE(out.find("failed: 2"), std::string::npos) << out;
  const auto aggregate = nlohmann::json::parse(read_file(d / "ensemble.json")).at("aggregate");
  EXPECT_EQ(aggregate.at("key"), "load_step");
  EXPECT_EQ(aggregate.at("realizations"), 3);

  // The same command: the three finished realisations are not run again.
  out = ensemble(bad, st);
  EXPECT_EQ(st, 4) << out;
  EXPECT_NE(out.find("3 finished earlier, 0 to continue from their checkpoints, 1 to run"), std::string::npos) << out;
  EXPECT_EQ(count(read_file(d / "logs" / "realization_0000.log"), "== fracdem ensemble"), 1);

  // The override gone: only realisation 2 runs, and the ensemble is the clean one.
  out = ensemble(base, st);
  EXPECT_EQ(st, 0) << out;
  EXPECT_NE(out.find("3 finished earlier"), std::string::npos) << out;
  rows = report(d);
  for (const auto& r : rows) EXPECT_EQ(r[2], "completed") << r[0];
  EXPECT_EQ(count(read_file(d / "logs" / "realization_0002.log"), "== fracdem ensemble"), 3);
  expect_same_statistics(local_four(), d, "the failed realisation rerun");
  if (!HasFailure()) fs::remove_all(d);
}

TEST(Ensemble, AnInterruptedEnsembleContinuesFromItsCheckpoints) {
  // 60 x 6 fibres, about 1 s a realisation; a checkpoint every 5 load steps.
  const std::vector<std::string> args = {"--set", "model.nx=60", "--set", "model.ny=6", "--set", "checkpoint.every=5",
                                         "--realizations", "2", "--jobs", "2", "--no-plots", "--quiet"};
  const fs::path whole = scratch("whole"), cut = scratch("cut");
  std::string cmd = fracdem_binary() + " ensemble " + scene();
  for (const auto& a : args) cmd += " " + a;
  int st = 0;
  std::string out = run_command(cmd + " --out " + whole.string(), st);
  ASSERT_EQ(st, 0) << out;

  std::vector<std::string> argv = {fracdem_binary(), "ensemble", scene()};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--out", cut.string()});
  const pid_t pid = spawn_silent(argv);
  ASSERT_GT(pid, 0);
  // Interrupt once realisation 0 has written its first checkpoint.
  const auto t0 = std::chrono::steady_clock::now();
  auto has_checkpoint = [&] {
    std::error_code ec;
    for (fs::directory_iterator it(cut / "realization_0000" / "checkpoints", ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".fdc") return true;
    return false;
  };
  while (!has_checkpoint() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGINT);
  int ws = 0;
  ASSERT_EQ(::waitpid(pid, &ws, 0), pid);
  ASSERT_TRUE(WIFEXITED(ws));
  EXPECT_EQ(WEXITSTATUS(ws), 130);
  auto rows = report(cut);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][2], "interrupted") << "realisation 0 finished before the interrupt; the test needs it longer";

  out = run_command(cmd + " --out " + cut.string(), st);
  ASSERT_EQ(st, 0) << out;
  rows = report(cut);
  for (const auto& r : rows) EXPECT_EQ(r[2], "completed") << r[0];
  EXPECT_NE(read_file(cut / "realization_0000" / "run.json").find("\"restarted_from\""), std::string::npos)
      << "realisation 0 did not continue from its checkpoint";
  expect_same_statistics(whole, cut, "interrupted and continued");
  for (const char* f : {"observables.csv", "breaks.csv", "cracks.csv"})
    EXPECT_TRUE(read_file(whole / "realization_0000" / f) == read_file(cut / "realization_0000" / f)) << f;
  if (!HasFailure()) fs::remove_all(whole), fs::remove_all(cut);
}

TEST(Ensemble, BadInputIsRefusedBeforeAnythingRuns) {
  const fs::path d = scratch("bad");
  int st = 0;
  std::string out = ensemble("--out " + d.string(), st);
  EXPECT_EQ(st, 1);
  EXPECT_NE(out.find("missing --realizations N"), std::string::npos) << out;
  out = ensemble("--realizations 0 --out " + d.string(), st);
  EXPECT_EQ(st, 1);
  EXPECT_NE(out.find("--realizations expects a whole number from 1"), std::string::npos) << out;
  out = ensemble("--realizations 4 --set-realization 9:model.nx=3 --out " + d.string(), st);
  EXPECT_EQ(st, 1);
  EXPECT_NE(out.find("--set-realization 9:… names no realisation (indices run from 0 to 3)"), std::string::npos) << out;
  out = ensemble("--realizations 4 --set model.nxx=3 --out " + d.string(), st);
  EXPECT_EQ(st, 2);
  EXPECT_NE(out.find("transverse_ply_small.yaml"), std::string::npos) << out;
  EXPECT_NE(out.find("nxx"), std::string::npos) << out;
  EXPECT_NE(out.find("nothing was run"), std::string::npos) << out;
  out = ensemble("--realizations 4 --set-realization 1:integrator.dt=-1 --out " + d.string(), st);
  EXPECT_EQ(st, 2);
  EXPECT_NE(out.find("with the overrides of realization 1"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d)) << "a refused ensemble created its folder";
}

TEST(Ensemble, AChangedSceneRerunsWhatItChangesAndALargerNAddsRealisations) {
  const fs::path d = scratch("grow");
  const std::string base = kSmall + " --jobs 2 --no-plots --out " + d.string();
  int st = 0;
  std::string out = ensemble(base + " --realizations 2", st);
  ASSERT_EQ(st, 0) << out;
  // Realisation 1 with another scene: it alone runs again.
  out = ensemble(base + " --realizations 2 --set-realization 1:quasi_static.max_strain=0.004", st);
  ASSERT_EQ(st, 0) << out;
  EXPECT_NE(out.find("1 finished earlier, 0 to continue from their checkpoints, 1 to run"), std::string::npos) << out;
  EXPECT_NE(read_file(d / "realization_0001" / "scene.resolved.yaml").find("max_strain: 0.004"), std::string::npos);
  // Back to the common scene and one more: realisation 0 stays, 1 runs again, 2 is new.
  out = ensemble(base + " --realizations 3", st);
  ASSERT_EQ(st, 0) << out;
  EXPECT_NE(out.find("1 finished earlier, 0 to continue from their checkpoints, 2 to run"), std::string::npos) << out;
  const auto rows = report(d);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows) EXPECT_EQ(r[2], "completed") << r[0];
  EXPECT_EQ(count(read_file(d / "logs" / "realization_0000.log"), "== fracdem ensemble"), 1);
  EXPECT_EQ(count(read_file(d / "logs" / "realization_0001.log"), "== fracdem ensemble"), 3);
  EXPECT_EQ(nlohmann::json::parse(read_file(d / "ensemble.json")).at("aggregate").at("realizations"), 3);
  if (!HasFailure()) fs::remove_all(d);
}

TEST(Ensemble, DrawsABandPlotPerObservable) {
  // A 10 x 6 spring lattice pulled for 200 steps: two realisations, then the plots
  // (scripts/plot_ensemble.py from the build's share/fracdem, with matplotlib).
  const fs::path d = scratch("plots");
  int st = 0;
  const std::string out = run_command(fracdem_binary() + " ensemble " + source_dir() +
                                          "/scenes/lattice_tension.yaml --realizations 2 --jobs 2 --set model.nx=10"
                                          " --set model.ny=6 --set loading[1].group.x_above=8.75"
                                          " --set stop.max_steps=200 --out " + d.string(),
                                      st);
  ASSERT_EQ(st, 0) << out;
  EXPECT_NE(out.find("ensemble: plots in"), std::string::npos) << out;
  for (const char* name : {"stress", "broken_bonds", "potential_energy"}) {
    const std::string png = read_file(d / "aggregate" / "plots" / (std::string(name) + ".png"));
    EXPECT_GT(png.size(), 10000u) << name;
    EXPECT_EQ(png.substr(0, 4), "\x89PNG") << name;
  }
  EXPECT_FALSE(fs::exists(d / "aggregate" / "plots" / "time.png")) << "the clock has no plot of its own";
  if (!HasFailure()) fs::remove_all(d);
}
