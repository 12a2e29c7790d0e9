// run.log and run.json of a run through the binary, the ensemble's reading of
// run.json, measure.progress, and the ETA and exit-reason helpers.

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "ensemble_realization.hpp"
#include "harness.hpp"
#include "run_report.hpp"
#include "stop_conditions.hpp"

namespace fs = std::filesystem;
using namespace fracdem;
using namespace fracdem::test;

namespace {

// A beam lattice pulled for 400 steps: a few breaks, rows, about 0.1 s.
const char* kScene =
    "fracdem: 1\nseed: 5\n"
    "model: {type: square_lattice, nx: 12, ny: 4, spacing: 1.0, density: 1.0}\n"
    "bonds: [{type: timoshenko_beam, E: 100.0, width: 0.3}]\n"
    "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}, theta_max: 0.2}]\n"
    "loading:\n"
    "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}\n"
    "  - {type: velocity, group: {x_above: 10.5}, v: [0.05, 0], dofs: xyt}\n"
    "integrator: {type: velocity_verlet, dt: 0.01}\n"
    "output: [{type: csv, every: 100}]\n"
    "stop: {max_steps: 400}\n";

fs::path folder(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("fracdem_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

fs::path write_scene(const fs::path& dir, const std::string& text) {
  const fs::path s = dir / "scene.yaml";
  std::ofstream(s) << text;
  return s;
}

}  // namespace

TEST(RunRecords, RunLogHasTheCommandLineAWarningAndTheFinalLine) {
  const fs::path dir = folder("log");
  const fs::path scene = write_scene(dir, kScene), out = dir / "out";
  int status = -1;
  // A plugin folder that does not exist: a warning the run prints before its folder is open.
  const std::string cmd = "FRACDEM_PLUGIN_PATH=/nonexistent/fracdem_plugins " + fracdem_binary() + " run " +
                          scene.string() + " --out " + out.string() + " --set stop.max_steps=300";
  const std::string printed = run_command(cmd, status);
  ASSERT_EQ(status, 0) << printed;
  const std::string log = read_file(out / "run.log");
  EXPECT_EQ(log.rfind("$ fracdem run " + scene.string() + " --out " + out.string() + " --set stop.max_steps=300\n", 0), 0u)
      << log;
  EXPECT_NE(log.find("# started "), std::string::npos) << log;
  EXPECT_NE(log.find("warning: FRACDEM_PLUGIN_PATH names /nonexistent/fracdem_plugins"), std::string::npos) << log;
  EXPECT_NE(log.find("fracdem: max_steps reached after 300 steps"), std::string::npos) << log;
  EXPECT_EQ(log.find('\r'), std::string::npos) << "a terminal redraw in run.log";
  // Everything the log has was printed too (the terminal keeps every line).
  for (const char* line : {"warning: FRACDEM_PLUGIN_PATH", "fracdem: max_steps reached after 300 steps"})
    EXPECT_NE(printed.find(line), std::string::npos) << line << "\n" << printed;
  // --quiet keeps the terminal quiet but the record whole; a second run replaces the log.
  const std::string quiet = run_command(fracdem_binary() + " run " + scene.string() + " --out " + out.string() + " --quiet", status);
  ASSERT_EQ(status, 0) << quiet;
  EXPECT_EQ(quiet.find("max_steps reached"), std::string::npos) << quiet;
  const std::string log2 = read_file(out / "run.log");
  EXPECT_NE(log2.find("fracdem: max_steps reached after 400 steps"), std::string::npos) << log2;
  EXPECT_EQ(log2.find("FRACDEM_PLUGIN_PATH"), std::string::npos) << "the earlier run's log was kept:\n" << log2;
  fs::remove_all(dir);
}

TEST(RunRecords, RunJsonParsesAndHasTheRunsRecord) {
  const fs::path dir = folder("json");
  const fs::path scene = write_scene(dir, kScene), out = dir / "out";
  int status = -1;
  const std::string printed =
      run_command(fracdem_binary() + " run " + scene.string() + " --out " + out.string() + " --profile --quiet", status);
  ASSERT_EQ(status, 0) << printed;
  const auto j = nlohmann::json::parse(read_file(out / "run.json"));
  // The keys it always had, with their meaning.
  EXPECT_EQ(j.at("status"), "completed");
  EXPECT_EQ(j.at("stop_reason"), "max_steps reached");
  EXPECT_EQ(j.at("steps"), 400);
  EXPECT_EQ(j.at("seed"), 5);
  EXPECT_EQ(j.at("scene_file"), scene.string());
  for (const char* key : {"fracdem_version", "abi_version", "threads", "particles", "time", "wall_seconds",
                          "steps_per_second", "broken_bonds", "plugins", "scene"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("scene").at("model").at("nx"), 12);
  // The new ones.
  EXPECT_EQ(j.at("exit_reason"), "max_steps");
  for (const char* key : {"started", "ended"}) {
    const std::string t = j.at(key);
    EXPECT_EQ(t.size(), 20u) << key << " " << t;  // 2025-01-31T12:00:00Z
    EXPECT_EQ(t.back(), 'Z') << t;
    EXPECT_EQ(t[10], 'T') << t;
  }
  EXPECT_LE(j.at("started").get<std::string>(), j.at("ended").get<std::string>());
  EXPECT_FALSE(j.at("host").get<std::string>().empty());
  EXPECT_NE(j.at("command_line").get<std::string>().find("fracdem run " + scene.string()), std::string::npos);
  EXPECT_FALSE(j.at("source_revision").get<std::string>().empty());
  EXPECT_TRUE(j.at("warnings").is_array());
  EXPECT_TRUE(j.at("analyses").is_array());
  for (const auto& p : j.at("plugins")) EXPECT_FALSE(p.at("version").get<std::string>().empty()) << p.dump();
  ASSERT_TRUE(j.contains("profile"));
  EXPECT_EQ(j.at("profile").at("steps"), 400);
  EXPECT_FALSE(j.at("profile").at("stages").empty());
  EXPECT_TRUE(j.at("profile").at("stages")[0].contains("seconds"));
  // Without --profile, no profile.
  run_command(fracdem_binary() + " run " + scene.string() + " --out " + out.string() + " --quiet", status);
  ASSERT_EQ(status, 0);
  EXPECT_FALSE(nlohmann::json::parse(read_file(out / "run.json")).contains("profile"));
  fs::remove_all(dir);
}

TEST(RunRecords, AnAnalysisIsListedWithItsPlugin) {
  const fs::path dir = folder("analysis");
  const std::string ply =
      "fracdem: 1\nseed: 3\n"
      "model: {type: transverse_ply, nx: 12, ny: 4, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
      "bonds:\n  - {type: central_spring, family: bulk, k: 1.0}\n  - {type: central_spring, family: interface, k: 1.0}\n"
      "integrator: {type: velocity_verlet, dt: 0.2}\n"
      "loading: [{type: stretch, group: {name: rails}, axis: x, strain_rate: 1.0}]\n"
      "damping: {type: viscous, gamma: 0.3}\n"
      "quasi_static: {strain_step: 1.0e-3, max_strain: 0.003, affine: true}\n"
      "analyses: [{type: transverse_ply}]\n"
      "measure: {progress: \"strain, stress, segmentation_cracks\"}\n"
      "stop: {max_steps: 1000000}\n";
  const fs::path scene = write_scene(dir, ply), out = dir / "out";
  int status = -1;
  const std::string printed = run_command(fracdem_binary() + " run " + scene.string() + " --out " + out.string(), status);
  ASSERT_EQ(status, 0) << printed;
  const auto j = nlohmann::json::parse(read_file(out / "run.json"));
  EXPECT_EQ(j.at("exit_reason"), "max_strain");
  ASSERT_EQ(j.at("analyses").size(), 1u) << j.at("analyses").dump();
  EXPECT_EQ(j.at("analyses")[0].at("name"), "transverse_ply");
  EXPECT_FALSE(j.at("analyses")[0].at("version").get<std::string>().empty());
  fs::remove_all(dir);
}

TEST(RunRecords, AnUnknownProgressObservableIsRefusedBeforeAnyStep) {
  const fs::path dir = folder("progress");
  const fs::path scene = write_scene(dir, kScene);
  int status = -1;
  const std::string out = run_command(
      fracdem_binary() + " check " + scene.string() + " --set 'measure.progress=strain, stres'", status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("measure.progress: no observable 'stres' (did you mean 'stress'?)"), std::string::npos) << out;
  EXPECT_NE(out.find("the observables of this scene are: time, step"), std::string::npos) << out;
  run_command(fracdem_binary() + " check " + scene.string() + " --set 'measure.progress=strain, broken_bonds'", status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(split_progress_names("strain, stress,segmentation_cracks  damage"),
            (std::vector<std::string>{"strain", "stress", "segmentation_cracks", "damage"}));
  fs::remove_all(dir);
}

TEST(RunRecords, TheEnsembleReadsStatusStepsAndWallTimeOfRunJson) {
  const fs::path dir = folder("ensemble_read");
  std::ofstream(dir / "ok.json") << R"({"status": "completed", "steps": 123456789012, "wall_seconds": 2.5,)"
                                 << R"( "stop_reason": "a \"quoted\" reason, steps: 7", "scene": {"steps": 3}})";
  runner::RunJson r = runner::read_run_json(dir / "ok.json");
  EXPECT_TRUE(r.present);
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(r.steps, std::optional<long long>(123456789012LL));
  EXPECT_EQ(r.wall_seconds, std::optional<double>(2.5));
  // Key order and layout are the writer's business; the nested "steps" of the scene is not the run's.
  std::ofstream(dir / "reordered.json") << R"({"scene": {"steps": 3},"wall_seconds":1,"steps":9,"status":"failed"})";
  r = runner::read_run_json(dir / "reordered.json");
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.steps, std::optional<long long>(9));
  std::ofstream(dir / "cut.json") << R"({"status": "completed", "steps": 1)";
  EXPECT_FALSE(runner::read_run_json(dir / "cut.json").present);
  EXPECT_FALSE(runner::read_run_json(dir / "missing.json").present);
  fs::remove_all(dir);
}

TEST(RunRecords, EnsembleRealizationsHaveRunLogsAndTheirStepsAreRead) {
  const fs::path dir = folder("ensemble");
  const fs::path scene = write_scene(dir, kScene), out = dir / "ens";
  int status = -1;
  const std::string printed = run_command(fracdem_binary() + " ensemble " + scene.string() +
                                              " --realizations 2 --jobs 2 --no-plots --quiet --out " + out.string(),
                                          status);
  ASSERT_EQ(status, 0) << printed;
  const std::string csv = read_file(out / "realizations.csv");
  EXPECT_NE(csv.find("0,5,completed,0,400,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("1,6,completed,0,400,"), std::string::npos) << csv;
  for (const char* r : {"realization_0000", "realization_0001"})
    EXPECT_NE(read_file(out / r / "run.log").find("max_steps reached after 400 steps"), std::string::npos) << r;
  const auto e = nlohmann::json::parse(read_file(out / "ensemble.json"));
  EXPECT_EQ(e.at("completed"), 2);
  // The same command again: both finished earlier (read back from run.json), nothing rerun.
  run_command(fracdem_binary() + " ensemble " + scene.string() + " --realizations 2 --no-plots --quiet --out " +
                  out.string(),
              status);
  ASSERT_EQ(status, 0);
  const auto again = nlohmann::json::parse(read_file(out / "ensemble.json"));
  EXPECT_EQ(again.at("completed_earlier"), 2);
  EXPECT_NE(read_file(out / "realizations.csv").find("0,5,completed,0,400,"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Eta, TheNearestLimitAtThePaceSoFar) {
  LimitProgress first{{0.0, 0.1}, false}, now{{0.5, 0.2}, false};
  // 10 s: limit 0 went 0 -> 0.5 (10 s more), limit 1 went 0.1 -> 0.2 (80 s more): the nearer wins.
  EXPECT_DOUBLE_EQ(eta_seconds(10.0, first, now), 10.0);
  now.done = {0.05, 0.9};
  EXPECT_NEAR(eta_seconds(10.0, first, now), 10.0 * 0.1 / 0.8, 1e-12);
  // No limit advanced, no time passed, or no limit at all: no estimate.
  EXPECT_LT(eta_seconds(10.0, first, first), 0);
  EXPECT_LT(eta_seconds(0.0, first, now), 0);
  EXPECT_LT(eta_seconds(10.0, LimitProgress{}, LimitProgress{}), 0);
  // Done: nothing left.
  now.done = {1.0, 0.3};
  EXPECT_DOUBLE_EQ(eta_seconds(10.0, first, now), 0.0);
  EXPECT_EQ(format_duration(41.2), "41s");
  EXPECT_EQ(format_duration(189), "3m09s");
  EXPECT_EQ(format_duration(3720), "1h02m");
}

TEST(Eta, ExitReasonNamesTheStopCondition) {
  EXPECT_EQ(exit_reason(0, "max_steps reached"), "max_steps");
  EXPECT_EQ(exit_reason(0, "max_time reached"), "max_time");
  EXPECT_EQ(exit_reason(0, "max_strain reached"), "max_strain");
  EXPECT_EQ(exit_reason(0, "broken in two"), "broken_in_two");
  EXPECT_EQ(exit_reason(0, "static equilibrium (residual force 1e-09 <= 1e-08)"), "residual_force");
  EXPECT_EQ(exit_reason(0, "segmentation_cracks saturated at 51 (unchanged for 100 load steps)"), "until");
  EXPECT_EQ(exit_reason(0, "delaminated_fraction reached 0.96 (until: at_least 0.95)"), "until");
  EXPECT_EQ(exit_reason(1, "interrupted by a signal"), "interrupted");
  EXPECT_EQ(exit_reason(2, "max_steps reached; and cannot write run.json"), "failed");
}
