// Time step of a settled bed of 40 000 polydisperse disks (issue 4,
// docs/performance.md): random_disks (400 × 100 sites, radii 3.5 to 5 mm) in a
// clamped container of disks, hertz_disk with normal damping and Coulomb
// friction (so rotations are integrated), gravity, velocity Verlet; 1 and 2
// threads. Counter particle_steps_per_s = particles × steps / second, particles
// counting the container disks. Also reported: touching pairs per particle and the
// coordination number, candidate pairs per particle, broad-phase rebuilds per
// 1000 steps.
//
// The bed is settled once per process before the first benchmark (not timed,
// about half a minute on 2 threads), without friction, because hertz_disk's
// friction has no static part (|F_t| = min(m γ_t |v_t|, μ F_n)): a bed settled
// with friction is looser than a frictionless jammed one and keeps creeping
// towards it. The loose jittered packing, frictionless and with γ_n = 10 000 /s,
// falls under gravity until the kinetic energy has peaked and fallen below 2 % of
// its peak; then the bench damps all free velocities (multiplied by 0.999 per
// step, γ = 50 /s) until the kinetic energy is below 1e-5 of the energy the fall
// released (at most 20 000 steps). The frictional scene then starts at rest from
// these positions: a frictionless equilibrium is one with friction too, so the bed
// stays put (kinetic_energy_over_released about 1e-7, no neighbour-list rebuild)
// while the law computes friction for every touching pair each step.
// After the timed loop an untimed probe of 1000 steps times each pipeline stage
// (printed to stderr) and counts the rebuilds.
// Run in Release: build/release/bin/bench_disks_step

#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "scene.hpp"
#include "simulation.hpp"

namespace {

constexpr int kNx = 400, kNy = 100;
constexpr double kQuench = 0.999;  // velocity factor per step while settling: γ = 50 /s
constexpr long kQuenchMax = 20000;

// friction false: the bed without friction and with stronger normal damping, for settling.
std::string scene_text(bool friction) {
  const double s = 0.01;
  return "fracdem: 1\nseed: 4\n"
         "model: {type: random_disks, nx: " + std::to_string(kNx) + ", ny: " + std::to_string(kNy) +
         ", spacing: 0.01, r_min: 0.0035, r_max: 0.005, density: 2500, jitter: 0.8, walls: true, wall_spacing: 1.0}\n"
         "contacts: [{type: hertz_disk, E: 2.0e9, nu: 0.3, " +
         std::string(friction ? "gamma_n: 3000, mu: 0.5, gamma_t: 3000" : "gamma_n: 10000") + "}]\n"
         "neighbors: {skin: 1.0e-3}\n"
         "gravity: {g: [0, -9.81]}\n"
         "integrator: {type: velocity_verlet, dt: 2.0e-5}\n"
         "loading: [{type: velocity, group: {x_below: 0}, v: [0, 0], dofs: xyt},\n"
         "          {type: velocity, group: {x_above: " + std::to_string(kNx * s) + "}, v: [0, 0], dofs: xyt},\n"
         "          {type: velocity, group: {y_below: 0}, v: [0, 0], dofs: xyt}]\n"
         "stop: {max_steps: 1000000000}\n";
}

double gravity_energy(const fracdem::ParticleState& P) {
  double e = 0;
  for (std::size_t p = 0; p < P.n; ++p)
    if (P.inv_mass_y[p] != 0.0) e += P.mass[p] * 9.81 * P.y[p];
  return e;
}

struct Built {
  std::unique_ptr<fracdem::Scene> scene;
  std::unique_ptr<fracdem::Simulation> sim;
};

struct Bed {
  fracdem::PluginCatalog catalog;
  Built settle, bench;
  std::string error;
  long settle_steps = 0;
  double settle_seconds = 0, released = 0, ke_settled = 0;
};

bool build(Bed& b, Built& out, bool friction) {
  fracdem::Diagnostics diag;
  out.scene = std::make_unique<fracdem::Scene>(fracdem::load_scene_text(scene_text(friction), "bench", {}, b.catalog, diag));
  if (!diag.empty()) {
    b.error = diag.format();
    return false;
  }
  out.sim = std::make_unique<fracdem::Simulation>(*out.scene, b.catalog);
  return true;
}

// Builds the scenes and settles the bed (see the file comment).
Bed& bed() {
  static Bed* b = [] {
    auto* b = new Bed;
    if (!build(*b, b->settle, false) || !build(*b, b->bench, true)) return b;
    auto& sim = *b->settle.sim;
    auto& P = sim.world().particles;
    const auto t0 = std::chrono::steady_clock::now();
    omp_set_num_threads(2);
    sim.prepare();
    const double e0 = gravity_energy(P);
    double peak = 0, ke = 0;
    long k = 0;
    for (;; ++k) {  // the fall: until the kinetic energy is 2 % of its peak
      sim.step();
      if (k % 100) continue;
      ke = sim.kinetic_energy();
      peak = std::max(peak, ke);
      if ((peak > 0 && ke < 0.02 * peak && k > 1000) || k > 200000) break;
    }
    b->released = e0 - gravity_energy(P);
    for (long q = 0; q < kQuenchMax; ++q, ++k) {  // extra damping of the free components
      sim.step();
      for (std::size_t p = 0; p < P.n; ++p) P.vx[p] *= kQuench, P.vy[p] *= kQuench;
      if (q % 100 == 0 && sim.kinetic_energy() < 1e-5 * b->released) break;
    }
    b->settle_steps = k;
    b->ke_settled = sim.kinetic_energy();
    // The frictional bed starts from the settled positions, at rest.
    auto& Q = b->bench.sim->world().particles;
    Q.x = P.x, Q.y = P.y;
    b->bench.sim->prepare();
    b->settle_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr,
                 "bench_disks_step: settled %zu particles in %ld steps (%.1f s on 2 threads); the fall released "
                 "%.4g J, kinetic energy left %.3g J\n",
                 P.n, b->settle_steps, b->settle_seconds, b->released, b->ke_settled);
    b->settle.sim.reset();
    return b;
  }();
  return *b;
}

void disks(benchmark::State& st) {
  Bed& b = bed();
  if (!b.bench.sim) {
    st.SkipWithError(b.error.c_str());
    return;
  }
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& sim = *b.bench.sim;
  const auto& W = sim.world();
  for (int k = 0; k < 20; ++k) sim.step();  // warm caches and the thread pool
  const double ke0 = sim.kinetic_energy();
  for (auto _ : st) sim.step();
  // Untimed: contact statistics, and a probe that times each stage (the loop of
  // Simulation::step(), fixed Δt) and counts the neighbour-list rebuilds.
  const auto& C = W.contacts;
  const double n = static_cast<double>(W.particles.n);
  std::size_t touching = 0;
  for (double o : C.overlap) touching += o > 0;
  const long probe = 1000;
  const std::size_t builds0 = sim.broad_phase()->builds();
  auto& stages = sim.stages();
  std::vector<double> secs(stages.size(), 0.0);
  auto& w = sim.world();
  for (long k = 0; k < probe; ++k)
    for (std::size_t s = 0; s < stages.size(); ++s) {
      const auto t0 = std::chrono::steady_clock::now();
      if (stages[s].run) stages[s].run();  // VI and VII run between steps, not here
      if (s == 0) w.time += w.dt, ++w.step;
      secs[s] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  const long rebuilds = static_cast<long>(sim.broad_phase()->builds() - builds0);
  double total = 0;
  for (double t : secs) total += t;
  std::fprintf(stderr, "bench_disks_step: %ld threads, stages over %ld steps:", st.range(0), probe);
  for (std::size_t s = 0; s < stages.size(); ++s)
    std::fprintf(stderr, " %s %.1f %%;", stages[s].name.c_str(), 100.0 * secs[s] / total);
  std::fprintf(stderr, " %.0f us per step\n", 1e6 * total / probe);
  st.counters["particles"] = n;
  st.counters["particle_steps_per_s"] = benchmark::Counter(n * st.iterations(), benchmark::Counter::kIsRate);
  st.counters["touching_per_particle"] = touching / n;
  st.counters["coordination"] = 2.0 * touching / n;
  st.counters["candidates_per_particle"] = C.size() / n;
  st.counters["rebuilds_per_1000_steps"] = rebuilds * 1000.0 / probe;
  st.counters["kinetic_energy_over_released"] = ke0 / b.released;
}

}  // namespace

BENCHMARK(disks)->Name("verlet_hertz_friction_settled_40k")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
