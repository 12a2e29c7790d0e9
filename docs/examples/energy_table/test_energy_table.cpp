// Tests of the energy table with the installed test kit: its rows against the
// session's observables, the energy balance of an undamped lattice, threads,
// restart (the file continues without a repeated or missing row) and its
// reference case.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

// A shaken, undamped 6 x 4 spring patch, free: its total energy is conserved.
const std::string kFree = ft::lattice_scene(6, 4, R"(bonds: [{type: central_spring, k: 1.0}]
integrator: {type: velocity_verlet, dt: 0.02}
output: [{type: energy_table, every: 10}]
stop: {max_steps: 1000}
)");
ft::CheckOptions shaken() {
  ft::CheckOptions o;
  o.perturb = {.seed = 2, .position = 0.02, .velocity = 0.01};
  return o;
}

struct Row {
  long long step;
  double time, kinetic, potential, total;
};
std::vector<Row> read_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,time,kinetic,potential,total");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r{};
    EXPECT_EQ(std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf,%lf", &r.step, &r.time, &r.kinetic, &r.potential, &r.total), 5)
        << line;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

// Every 10th step a row, its numbers the session's own observables (%.17g: exact).
TEST(EnergyTable, WritesTheObservablesEveryTenSteps) {
  ft::TemporaryFolder out;
  fracdem::Session s = ft::session(kFree);
  ft::perturb(s, shaken().perturb);
  s.prepare();
  s.open_outputs(out.path());
  std::vector<Row> expected;
  for (int n = 0; n <= 100; ++n) {
    if (n > 0) s.step();
    s.write_outputs(false);
    if (n % 10 == 0)
      expected.push_back({n, s.time(), s.observable("kinetic_energy"), s.observable("potential_energy"), 0});
  }
  s.close_outputs();
  const auto rows = read_rows(out / "energies.csv");
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].step, expected[k].step);
    EXPECT_EQ(rows[k].time, expected[k].time);
    EXPECT_EQ(rows[k].kinetic, expected[k].kinetic);
    EXPECT_EQ(rows[k].potential, expected[k].potential);
    EXPECT_EQ(rows[k].total, expected[k].kinetic + expected[k].potential);
  }
}

// Velocity Verlet conserves the energy of the free patch to O((ω Δt)²): over
// 1000 steps the total stays within 1e-3 of its start (ω_max Δt ≈ 0.07).
TEST(EnergyTable, ShowsTheEnergyBalanceOfAFreeLattice) {
  ft::TemporaryFolder out;
  fracdem::Session s = ft::session(kFree);
  ft::perturb(s, shaken().perturb);
  fracdem::RunSettings run;
  run.out_dir = out.path();
  run.quiet = true;
  ASSERT_EQ(s.run(run).status, fracdem::RunStatus::Completed);
  const auto rows = read_rows(out / "energies.csv");
  ASSERT_GT(rows.size(), 50u);
  for (const Row& r : rows) EXPECT_NEAR(r.total, rows.front().total, 1e-3 * rows.front().total) << "step " << r.step;
}

TEST(EnergyTable, SameOnOneAndTwoThreads) { ft::expect_thread_independent(kFree, 200, shaken()); }
// The restart at step 95 lies between two rows: the file is cut back to the row of step 90.
TEST(EnergyTable, RestartFromACheckpointContinuesTheFile) { ft::expect_restart_identical(kFree, 200, 95, shaken()); }

FRACDEM_REFERENCE_CASES(EnergyTableReference, FRACDEM_TEST_SOURCE_DIR "/reference");
