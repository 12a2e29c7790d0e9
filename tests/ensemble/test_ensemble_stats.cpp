// The ensemble statistics (ensemble_aggregate.hpp) against values worked by hand
// and by numpy: sample standard deviation, percentiles by linear interpolation
// (numpy's default), rows matched on the key, realisations that stop early.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ensemble_aggregate.hpp"

using namespace fracdem::runner;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RealizationData run(int index, std::vector<std::vector<double>> rows) {
  RealizationData d;
  d.index = index;
  d.seed = 100 + index;
  d.names = {"load_step", "strain", "stress"};
  d.rows = std::move(rows);
  return d;
}

}  // namespace

TEST(EnsembleStats, MeanStdAndPercentilesMatchNumpy) {
  // numpy: np.mean, np.std(ddof=1), np.percentile(v, [5, 50, 95]) of [4, 1, 3, 2]
  const Stats s = stats_of({4, 1, 3, 2});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.std, 1.2909944487358056, 1e-15);
  EXPECT_NEAR(s.p05, 1.15, 1e-15);
  EXPECT_NEAR(s.p50, 2.5, 1e-15);
  EXPECT_NEAR(s.p95, 3.85, 1e-15);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 4);
  const Stats one = stats_of({7});  // a single realisation: no spread
  EXPECT_EQ(one.std, 0);
  EXPECT_EQ(one.p05, 7);
  EXPECT_EQ(one.p95, 7);
}

TEST(EnsembleStats, RowsMatchOnTheKeyAndCountTheRealisationsThatReachedIt) {
  const fs::path dir = fs::temp_directory_path() / ("fracdem_agg_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // Realisation 1 stops after load step 1 (it broke in two): load step 2 has n = 1.
  const std::vector<RealizationData> runs = {run(0, {{0, 0.0, 0}, {1, 0.1, 2}, {2, 0.2, 5}}),
                                             run(1, {{0, 0.0, 0}, {1, 0.1, 4}})};
  const AggregateSummary s = write_aggregate(runs, dir.string());
  EXPECT_EQ(s.key, "load_step");
  EXPECT_EQ(s.keys, 3u);
  EXPECT_EQ(s.realizations, 2u);
  EXPECT_EQ(slurp(dir / "observables.csv"),
            "load_step,n,strain_mean,strain_std,strain_p05,strain_p50,strain_p95,stress_mean,stress_std,stress_p05,"
            "stress_p50,stress_p95\n"
            "0,2,0,0,0,0,0,0,0,0,0,0\n"
            "1,2,0.1,0,0.1,0.1,0.1,3,1.41421356237,2.1,3,3.9\n"
            "2,1,0.2,0,0.2,0.2,0.2,5,0,5,5,5\n");
  // The peak stress of each realisation (5 and 4) and its final value (5 and 4).
  EXPECT_EQ(slurp(dir / "per_realization.csv"),
            "realization,seed,load_step_final,load_step_peak,strain_final,strain_peak,stress_final,stress_peak\n"
            "0,100,2,2,0.2,0.2,5,5\n"
            "1,101,1,1,0.1,0.1,4,4\n");
  const std::string ext = slurp(dir / "extremes.csv");
  EXPECT_NE(ext.find("stress,2,4.5,0.707106781187,4,5,4.5,0.707106781187,4,5\n"), std::string::npos) << ext;
  fs::remove_all(dir);
}

TEST(EnsembleStats, ARealisationWithOtherColumnsIsLeftOutWithAWarning) {
  const fs::path dir = fs::temp_directory_path() / ("fracdem_agg_cols_" + std::to_string(::getpid()));
  std::vector<RealizationData> runs = {run(0, {{0, 0, 1}}), run(1, {{0, 0, 3}})};
  runs[1].names[2] = "load";
  const AggregateSummary s = write_aggregate(runs, dir.string());
  EXPECT_EQ(s.realizations, 1u);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("realization 1"), std::string::npos) << s.warnings[0];
  fs::remove_all(dir);
}

TEST(EnsembleStats, ReadObservablesNamesTheLineOfABadNumber) {
  const fs::path f = fs::temp_directory_path() / ("fracdem_obs_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(f) << "step,stress\n0,1.5\n1,abc\n";
  try {
    read_observables(f.string());
    FAIL() << "a bad number was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":3: column stress: 'abc' is not a number"), std::string::npos) << e.what();
  }
  fs::remove(f);
}
