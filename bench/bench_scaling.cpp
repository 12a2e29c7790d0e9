// Step cost against particle count (issue 11, "Large single scenes"; docs/scaling.md):
// the triangular central-spring lattice and the square Timoshenko beam lattice,
// velocity Verlet, from 10k to 2.5M particles, on 1 and 2 threads.
//
// Counters: particle_steps_per_s = particles × steps / second of wall time;
// bytes_per_particle = growth of the resident set (VmRSS of /proc/self/status)
// while the scene is loaded, built, prepared and warmed up, per particle;
// peak_bytes_per_particle = the same for the peak resident set (VmHWM, reset
// through /proc/self/clear_refs just before the build), which also holds the
// generator's temporary bond list. The phases: ctor_bytes_per_particle and
// ctor_peak_bytes_per_particle after the Simulation constructor (generator,
// tables, plugin init), prepare_extra_bytes_per_particle the peak of prepare()
// above that (the time-step check's power iteration keeps copies of the state).
//
// Each scene is built once and kept while the benchmarks of that size run (both
// thread counts, all repetitions), outside the timed loop: a 2.5M lattice takes
// seconds to build. Iterations are fixed per size, about 3·10⁷ particle-steps.
// Run in Release:
//   build/release/bin/bench_scaling --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <utility>

#include "scene.hpp"
#include "simulation.hpp"

namespace {

// "VmRSS" or "VmHWM" of this process in bytes; 0 when /proc is not there.
double proc_status_bytes(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t k = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, k, key) == 0 && line.size() > k && line[k] == ':')
      return 1024.0 * std::stod(line.substr(k + 1));  // "VmRSS:   123456 kB"
  return 0;
}

// Resets VmHWM to the current resident set (Linux 4.0 and later).
void reset_peak_rss() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

std::string spring_scene(int side) {
  // As bench_lattice_step's verlet_springs: side × side particles, about 3 bonds each.
  return "fracdem: 1\nseed: 1\n"
         "model: {type: triangular_lattice, nx: " + std::to_string(side) + ", ny: " + std::to_string(side) +
         ", spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n"
         "integrator: {type: velocity_verlet, dt: 0.05}\n"
         "loading: [{type: velocity, group: {x_below: 0.25}, v: [-1.0e-3, 0], dofs: x},\n"
         "          {type: velocity, group: {x_above: " + std::to_string(side - 1.0) + "}, v: [1.0e-3, 0], dofs: x}]\n"
         "stop: {max_steps: 1000000000}\n";
}

std::string beam_scene(int side) {
  // As bench_beam_step's verlet_beams: side × side nodes, about 2 beams each, x, y and θ.
  return "fracdem: 1\nseed: 1\n"
         "model: {type: square_lattice, nx: " + std::to_string(side) + ", ny: " + std::to_string(side) +
         ", spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.2}]\n"
         "integrator: {type: velocity_verlet, dt: 0.1}\n"
         "loading: [{type: velocity, group: {x_below: 0.5}, v: [-1.0e-3, 0], dofs: x},\n"
         "          {type: velocity, group: {x_above: " + std::to_string(side - 1.5) + "}, v: [1.0e-3, 0], dofs: x}]\n"
         "stop: {max_steps: 1000000000}\n";
}

// The scene of the running benchmark, kept between its repetitions and thread counts.
struct Built {
  std::string key;
  std::unique_ptr<fracdem::PluginCatalog> catalog;
  std::unique_ptr<fracdem::Scene> scene;
  std::unique_ptr<fracdem::Simulation> sim;
  double rss_growth = 0, peak_growth = 0, build_seconds = 0;
  double ctor_growth = 0, ctor_peak = 0, prepare_peak = 0;  // after the constructor, after prepare()
  std::size_t bonds = 0;
};

Built& cached(bool beams, int side, std::string& error) {
  static Built b;
  const std::string key = (beams ? "beams/" : "springs/") + std::to_string(side);
  if (b.key == key) return b;
  b.sim.reset();  // the previous size goes first, so its pages do not count here
  b.scene.reset();
  b.catalog.reset();
  b.key.clear();
  // Hands the freed pages back to the system: otherwise the next scene reuses
  // them (glibc keeps freed heap below its adaptive mmap threshold, up to 32 MB
  // a block) and the resident set does not grow by what the scene takes.
  malloc_trim(0);
  omp_set_num_threads(1);
  const double rss0 = proc_status_bytes("VmRSS");
  reset_peak_rss();
  const double hwm0 = proc_status_bytes("VmHWM");
  const auto t0 = std::chrono::steady_clock::now();
  b.catalog = std::make_unique<fracdem::PluginCatalog>();
  fracdem::Diagnostics diag;
  b.scene = std::make_unique<fracdem::Scene>(
      fracdem::load_scene_text(beams ? beam_scene(side) : spring_scene(side), "bench", {}, *b.catalog, diag));
  if (!diag.empty()) {
    error = diag.format();
    return b;
  }
  b.sim = std::make_unique<fracdem::Simulation>(*b.scene, *b.catalog);
  b.ctor_growth = proc_status_bytes("VmRSS") - rss0;
  b.ctor_peak = proc_status_bytes("VmHWM") - hwm0;
  reset_peak_rss();
  const double rss1 = proc_status_bytes("VmRSS");
  b.sim->prepare();
  b.prepare_peak = proc_status_bytes("VmHWM") - rss1;  // above the built world
  for (int k = 0; k < 5; ++k) b.sim->step();  // every column written at least once
  b.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  b.rss_growth = proc_status_bytes("VmRSS") - rss0;
  b.peak_growth = std::max(b.ctor_peak, rss1 - rss0 + b.prepare_peak);
  b.bonds = 0;
  for (const auto& t : b.sim->world().bonds) b.bonds += t.size();
  b.key = key;
  return b;
}

void run(benchmark::State& st, bool beams) {
  const int side = static_cast<int>(st.range(0));
  const int threads = static_cast<int>(st.range(1));
  std::string error;
  Built& b = cached(beams, side, error);
  if (!b.sim) {
    st.SkipWithError(error.c_str());
    return;
  }
  omp_set_num_threads(threads);
  for (int k = 0; k < 10; ++k) b.sim->step();  // wakes the thread team, warms the caches
  for (auto _ : st) b.sim->step();
  const double n = static_cast<double>(b.sim->world().particles.n);
  st.counters["particles"] = n;
  st.counters["bonds_per_particle"] = b.bonds / n;
  st.counters["particle_steps_per_s"] = benchmark::Counter(n * st.iterations(), benchmark::Counter::kIsRate);
  st.counters["bytes_per_particle"] = b.rss_growth / n;
  st.counters["peak_bytes_per_particle"] = b.peak_growth / n;
  st.counters["ctor_bytes_per_particle"] = b.ctor_growth / n;
  st.counters["ctor_peak_bytes_per_particle"] = b.ctor_peak / n;
  st.counters["prepare_extra_bytes_per_particle"] = b.prepare_peak / n;
  st.counters["build_s"] = b.build_seconds;
}

void run_springs(benchmark::State& st) { run(st, false); }
void run_beams(benchmark::State& st) { run(st, true); }

// {side, threads}: 100² = 10k, 200² = 40k, 400² = 160k, 800² = 640k, 1000² = 1M and
// 1600² = 2.56M particles, both thread counts of a size one after the other, so each
// scene is built once. Fixed iterations: about 3·10⁷ particle-steps, at least 10 steps.
void register_all() {
  for (auto [name, fn] : {std::pair{"verlet_springs", &run_springs}, std::pair{"verlet_beams", &run_beams}})
    for (int side : {100, 200, 400, 800, 1000, 1600})
      for (int threads : {1, 2}) {
        const long n = static_cast<long>(side) * side;
        benchmark::RegisterBenchmark(name, fn)
            ->Args({side, threads})
            ->Iterations(std::max(10L, 30'000'000L / n))
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
