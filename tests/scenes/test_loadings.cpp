// Loadings: prescribed rotation, the force loading and static relaxation with
// the residual-force stop, through the kernel and through the runner.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::build;
using fracdem::test::fracdem_binary;
using fracdem::test::run_command;

namespace {
const std::string kBeamPair =
    "fracdem: 1\n"
    "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
    "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.1}]\n"
    "integrator: {type: velocity_verlet, dt: 0.01}\n";
}

TEST(Loadings, PrescribedRotationFollowsOmegaTExactly) {
  auto b = build(kBeamPair +
                 "loading: [{type: velocity, group: {x_below: 0.5}, v: [0, 0], omega: 0.2, dofs: xyt}]\n"
                 "stop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  for (int s = 0; s < 50; ++s) b.sim->step();
  EXPECT_DOUBLE_EQ(P.theta[0], 0.2 * b.world().time);
  EXPECT_EQ(P.omega[0], 0.2);
  EXPECT_EQ(P.x[0], 0.0);
  EXPECT_EQ(P.y[0], 0.0);
  // The turning clamp bends the beam: the free end feels a moment and moves.
  EXPECT_NE(P.theta[1], 0.0);
  EXPECT_NE(P.y[1], 0.0);
}

TEST(Loadings, DisplacementRampsRotationAndHoldsIt) {
  auto b = build(kBeamPair +
                 "loading: [{type: displacement, group: {x_below: 0.5}, u: [0, 0], rotation: 0.1, ramp_time: 0.2, "
                 "dofs: t}]\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  for (int s = 0; s < 10; ++s) b.sim->step();  // t = 0.1: half way
  EXPECT_NEAR(P.theta[0], 0.05, 1e-15);
  EXPECT_NEAR(P.omega[0], 0.5, 1e-15);
  for (int s = 0; s < 20; ++s) b.sim->step();  // past the ramp
  EXPECT_EQ(P.theta[0], 0.1);
  EXPECT_EQ(P.omega[0], 0.0);
}

TEST(Loadings, ForceLoadingRelaxesToTheStaticElongation) {
  // A spring k = 2 clamped at one end, pulled by F = 0.01 at the other: δ = F/k = 0.005.
  auto b = build(
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: central_spring, k: 2.0}]\n"
      "integrator: {type: velocity_verlet, dt: 0.05}\n"
      "loading:\n"
      "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}\n"
      "  - {type: force, group: {x_above: 0.5}, F: [0.01, 0]}\n"
      "damping: {type: viscous, gamma: 2.0}\n"  // ω = √2: near critical
      "stop: {max_steps: 100000, residual_force: 1e-14}\n");
  auto& P = b.world().particles;
  const auto r = fracdem::test::run_quiet(b);
  EXPECT_EQ(r.stop_reason.rfind("static equilibrium", 0), 0u) << r.stop_reason;
  EXPECT_LE(b.sim->residual_force(), 1e-14);
  // Residual 1e-14 at stiffness 2 leaves 5e-15 in δ.
  EXPECT_NEAR(P.x[1] - P.x0[1], 0.005, 1e-13);
  const auto obs = b.sim->observe();
  EXPECT_LE(obs.get("residual_force"), 1e-14);
}

TEST(Loadings, ForceRampDelaysTheEquilibriumVerdict) {
  // With a ramp the residual is tiny at the start: after the first step the load is
  // 0.01 · 0.05/1000 = 5e-7, below the tolerance 1e-6. Equilibrium may only be declared
  // once the ramp is over.
  auto b = build(
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: central_spring, k: 2.0}]\n"
      "integrator: {type: velocity_verlet, dt: 0.05}\n"
      "loading:\n"
      "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}\n"
      "  - {type: force, group: {x_above: 0.5}, F: [0.01, 0], ramp_time: 1000}\n"
      "damping: {type: viscous, gamma: 2.0}\n"
      "stop: {max_steps: 100000, residual_force: 1e-6}\n");
  const auto r = fracdem::test::run_quiet(b);
  EXPECT_GE(b.world().time, 1000.0) << r.stop_reason;
  EXPECT_EQ(r.stop_reason.rfind("static equilibrium", 0), 0u) << r.stop_reason;
  EXPECT_NEAR(b.world().particles.x[1] - 1.0, 0.005, 1e-6);
}

TEST(Loadings, RunnerReportsTheStaticSolution) {
  const fs::path dir = fs::temp_directory_path() / ("fracdem_static_" + std::to_string(::getpid()));
  const fs::path scene = dir / "static.yaml";
  fs::create_directories(dir);
  std::ofstream(scene) << "fracdem: 1\n"
                          "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
                          "bonds: [{type: central_spring, k: 2.0}]\n"
                          "integrator: {type: velocity_verlet, dt: 0.05}\n"
                          "loading:\n"
                          "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}\n"
                          "  - {type: force, group: {x_above: 0.5}, F: [0.01, 0]}\n"
                          "damping: {type: viscous, gamma: 2.0}\n"
                          "output: [{type: csv, every: 10}]\n"
                          "stop: {max_steps: 100000, residual_force: 1e-12}\n";
  int status;
  const std::string log = run_command(fracdem_binary() + " run " + scene.string() + " --out " + (dir / "out").string(), status);
  EXPECT_EQ(status, 0) << log;
  EXPECT_NE(log.find("fracdem: static equilibrium (residual force"), std::string::npos) << log;
  std::ifstream j(dir / "out" / "run.json");
  std::stringstream js;
  js << j.rdbuf();
  EXPECT_NE(js.str().find("\"residual_force\": "), std::string::npos) << js.str();
  std::ifstream csv(dir / "out" / "observables.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",residual_force"), std::string::npos) << header;
  fs::remove_all(dir);
}

TEST(Loadings, RotationalColumnsOnlyWhenNeeded) {
  int status;
  auto b = build(kBeamPair + "stop: {max_steps: 1}\n");
  EXPECT_TRUE(b.world().particles.has_rotations);
  EXPECT_FALSE(b.world().bonds[0].phi_i.empty());
  // A spring scene on the same generator keeps none, although the generator offers inertia.
  auto s = build(
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: central_spring, k: 2.0}]\n"
      "integrator: {type: gear5, dt: 0.05}\nstop: {max_steps: 1}\n");
  EXPECT_FALSE(s.world().particles.has_rotations);
  EXPECT_TRUE(s.world().particles.theta.empty());
  // A spring scene that prescribes a rotation asks for rotational DOFs itself.
  auto r = build(
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: central_spring, k: 2.0}]\n"
      "integrator: {type: gear5, dt: 0.05}\n"
      "loading: [{type: velocity, group: {x_below: 0.5}, v: [0, 0], omega: 1, dofs: t}]\n"
      "stop: {max_steps: 1}\n");
  EXPECT_TRUE(r.world().particles.has_rotations);
  (void)status;
}
