// Stability guards (issue 5, docs/physics.md "Critical time step"): the highest
// natural frequency measured by power iteration against analytic values (a
// Hertz pair at its overlap, a triangular spring lattice, a beam), the time-step
// warning firing on scenes built for it and on none of scenes/, and the runaway
// guard stopping an unstable run with step, particle and the critical step
// before anything turns into NaN.

#include <cmath>
#include <filesystem>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

TEST(CriticalDt, HertzPairAtItsOverlapHasOmegaSqrtKOverMeff) {
  // Two disks of mass 1, radius 0.5, overlapping by d: k = dF/dδ = 2 E* √(R* δ).
  const double E = 1e4, nu = 0.3, d = 1e-3;
  const double estar = E / (2 * (1 - nu * nu)), rstar = 0.25;
  auto b = build("fracdem: 1\n"
                 "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: " + num(1 - d) +
                 ", radius: 0.5, density: " + num(1 / (M_PI * 0.25)) + "}\n"
                 "contacts: [{type: hertz_disk, E: " + num(E) + ", nu: " + num(nu) + "}]\n"
                 "integrator: {type: velocity_verlet, dt: 1e-4}\nstop: {max_steps: 1}\n");
  ASSERT_NEAR(b.world().particles.mass[0], 1.0, 1e-12);
  b.sim->prepare();
  const double k = 2 * estar * std::sqrt(rstar * d);
  const double omega = std::sqrt(k / 0.5);
  // The secant stiffness of a 1e-7 r displacement differs from the tangent by
  // about (1e-7 r / δ)/4 = 1.25e-5 relative: the Hertz force is curved.
  EXPECT_NEAR(b.sim->highest_mode().omega_max, omega, 1e-4 * omega);
  EXPECT_NEAR(b.sim->critical_dt(), 2 / omega, 1e-4 * 2 / omega);
}

TEST(CriticalDt, TriangularLatticeApproachesSqrtSixFromBelow) {
  // Bulk maximum of the triangular spring lattice: ω = √6 √(k/m) (docs/physics.md
  // "Time step of a spring lattice");
  // a finite free lattice stays below it (a finite mode extended by zeros is a
  // trial vector of the infinite lattice) and power iteration approaches from below.
  auto b = build(fracdem::test::lattice(30, 30, 2.0) + "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  b.sim->prepare();
  const double m = b.world().particles.mass[0];
  const double bulk = std::sqrt(6 * 2.0 / m);
  const double w = b.sim->highest_mode().omega_max;
  EXPECT_LE(w, bulk * (1 + 1e-9));
  EXPECT_GT(w, 0.97 * bulk);  // 40 iterations
  EXPECT_TRUE(b.sim->warnings().empty());
}

TEST(CriticalDt, WarnsAboveOneNearTheLimitAndPastIt) {
  auto probe = build(fracdem::test::lattice(10, 10) + "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  probe.sim->prepare();
  const double w = probe.sim->highest_mode().omega_max;
  auto at = [&](double wdt) {
    auto b = build(fracdem::test::lattice(10, 10) + "integrator: {type: velocity_verlet, dt: " + num(wdt / w) +
                   "}\nstop: {max_steps: 1}\n");
    b.sim->prepare();
    return b.sim->warnings();
  };
  EXPECT_TRUE(at(0.9).empty());
  const auto coarse = at(1.5);
  ASSERT_EQ(coarse.size(), 1u);
  EXPECT_NE(coarse[0].find("fewer than 6 steps per period"), std::string::npos) << coarse[0];
  EXPECT_NE(coarse[0].find("integrator.dt"), std::string::npos);
  EXPECT_NE(coarse[0].find("test-scene:"), std::string::npos);  // located at the integrator block
  const auto near = at(1.9);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NE(near[0].find("within 10 % of the stability limit 2"), std::string::npos) << near[0];
  const auto past = at(2.5);
  ASSERT_EQ(past.size(), 1u);
  EXPECT_NE(past[0].find("beyond the stability limit"), std::string::npos) << past[0];
  EXPECT_NE(past[0].find("blow up"), std::string::npos);
}

TEST(CriticalDt, Gear5KnowsItsOwnLimit) {
  // Amplification-matrix limit of the fifth-order Gear corrector on an
  // oscillator: 0.313 with c0 = 3/16 (about 0.3 expected, docs/physics.md "Gear
  // predictor–corrector, fifth order").
  auto b = build(fracdem::test::lattice(10, 10) + "integrator: {type: gear5, dt: 0.01}\nstop: {max_steps: 1}\n");
  b.sim->prepare();
  const double w = b.sim->highest_mode().omega_max;
  EXPECT_NEAR(b.sim->critical_dt() * w, 0.3129, 5e-4);
  auto over = build(fracdem::test::lattice(10, 10) + "integrator: {type: gear5, dt: " + num(0.35 / w) +
                    "}\nstop: {max_steps: 1}\n");
  over.sim->prepare();
  ASSERT_EQ(over.sim->warnings().size(), 1u);
  EXPECT_NE(over.sim->warnings()[0].find("beyond the stability limit 0.31"), std::string::npos)
      << over.sim->warnings()[0];
}

TEST(CriticalDt, AdaptiveGearWarnsWhenDtMaxPassesTheLimit) {
  // Near equilibrium the error estimate lets the step grow to dt_max: past the
  // limit the motion settles into oscillation instead of coming to rest (a
  // quasi-static load step never relaxed in that case). Below it: no warning.
  auto probe = build(fracdem::test::lattice(10, 10) + "integrator: {type: gear5, dt: 0.01}\nstop: {max_steps: 1}\n");
  probe.sim->prepare();
  const double w = probe.sim->highest_mode().omega_max;
  auto adaptive = [&](double dt_max) {
    auto b = build(fracdem::test::lattice(10, 10) + "integrator: {type: gear5, dt: " + num(0.1 / w) +
                   ", tolerance: 1e-6, dt_min: " + num(0.01 / w) + ", dt_max: " + num(dt_max / w) +
                   "}\nstop: {max_steps: 1}\n");
    b.sim->prepare();
    return b.sim->warnings();
  };
  const auto over = adaptive(0.5);
  ASSERT_EQ(over.size(), 1u);
  EXPECT_NE(over[0].find("never comes to rest"), std::string::npos) << over[0];
  EXPECT_NE(over[0].find("dt_max below the critical step"), std::string::npos) << over[0];
  EXPECT_TRUE(adaptive(0.3).empty());
}

TEST(CriticalDt, RunawayGuardStopsAnUnstableRunBeforeNaN) {
  auto probe = build(fracdem::test::lattice(10, 10) + "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  probe.sim->prepare();
  const double w = probe.sim->highest_mode().omega_max;
  // ω Δt = 2.2: the fastest mode grows by about 2.6 per step from a tiny
  // perturbation (a small stretch).
  auto b = build(fracdem::test::lattice(10, 10) + "integrator: {type: velocity_verlet, dt: " + num(2.2 / w) + "}\n"
                 "loading:\n"
                 "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: x}\n"
                 "  - {type: velocity, group: {x_above: 9}, v: [1e-3, 0], dofs: x}\n"
                 "stop: {max_steps: 100000}\n");
  const auto r = fracdem::test::run_quiet(b);
  ASSERT_EQ(r.status, fracdem::RunStatus::Failed);
  EXPECT_NE(r.stop_reason.find("ran away"), std::string::npos) << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("critical time step at the start"), std::string::npos);
  EXPECT_NE(r.stop_reason.find("particle "), std::string::npos);
  EXPECT_LT(r.steps, 1000);
  for (double x : b.world().particles.x) EXPECT_TRUE(std::isfinite(x));
}

TEST(CriticalDt, NoSceneOfTheRepositoryWarns) {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const auto& e : fs::directory_iterator(fs::path(fracdem::test::source_dir()) / "scenes")) {
    if (e.path().extension() != ".yaml") continue;
    int status = 0;
    const std::string out =
        fracdem::test::run_command(fracdem::test::fracdem_binary() + " run " + e.path().string() + " --dry-run", status);
    EXPECT_EQ(status, 0) << e.path() << "\n" << out;
    EXPECT_EQ(out.find("warning"), std::string::npos) << e.path() << "\n" << out;
    EXPECT_NE(out.find("time step:"), std::string::npos);
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST(CriticalDt, KineticEnergyThresholdStopsABlowUp) {
  // An unstable step (ω Δt = 2.2) with a kinetic-energy limit: the guard fires
  // on its threshold, naming step and particle; a stable run under the same
  // limit is not stopped.
  auto probe = build(fracdem::test::lattice(10, 10) + "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  probe.sim->prepare();
  const double w = probe.sim->highest_mode().omega_max;
  auto scene = [&](double wdt) {
    return fracdem::test::lattice(10, 10) + "integrator: {type: velocity_verlet, dt: " + num(wdt / w) + "}\n"
           "loading:\n"
           "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: x}\n"
           "  - {type: velocity, group: {x_above: 9}, v: [1e-3, 0], dofs: x}\n"
           "stop: {max_steps: 400, max_kinetic_energy: 1e-3}\n";
  };
  auto bad = build(scene(2.2));
  const auto r = fracdem::test::run_quiet(bad);
  ASSERT_EQ(r.status, fracdem::RunStatus::Failed);
  EXPECT_NE(r.stop_reason.find("passed stop.max_kinetic_energy = 0.001 at step"), std::string::npos) << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("most energetic particle"), std::string::npos);
  auto good = build(scene(0.5));
  EXPECT_EQ(fracdem::test::run_quiet(good).status, fracdem::RunStatus::Completed);
}

TEST(CriticalDt, TheGuardsCheckTheFinalStateToo) {
  // 15 steps end between two checks (every 16): a blow-up in them must still fail the run.
  auto b = build(fracdem::test::lattice(10, 10) + "integrator: {type: velocity_verlet, dt: 1e6}\n"
                 "loading: [{type: force, group: {x_above: 9}, F: [1, 0]}]\n"
                 "stop: {max_steps: 15}\n");
  const auto r = fracdem::test::run_quiet(b);
  EXPECT_EQ(r.status, fracdem::RunStatus::Failed) << r.stop_reason;
  EXPECT_EQ(r.steps, 15);
}
