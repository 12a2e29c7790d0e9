#pragma once
// Shared body of the step benchmarks: builds a Simulation from scene text through
// the ordinary loader and plugin libraries, warms it up, times Simulation::step()
// and reports particle_steps_per_s = particles × steps / second.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "scene.hpp"
#include "simulation.hpp"

namespace fracdem::bench {

// Arguments of every step benchmark: {side of the lattice, threads}.
inline void lattice_sizes_and_threads(benchmark::internal::Benchmark* b) {
  b->Args({200, 1})->Args({400, 1})->Args({200, 2})->Args({400, 2})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

// warmup: untimed steps first (caches, thread pool; a loaded state for contact scenes).
inline void time_steps(benchmark::State& st, const std::string& scene_text, int threads, int warmup = 20) {
  omp_set_num_threads(threads);
  PluginCatalog catalog;
  Diagnostics diag;
  Scene scene = load_scene_text(scene_text, "bench", {}, catalog, diag);
  if (!diag.empty()) {
    st.SkipWithError(diag.format().c_str());
    return;
  }
  Simulation sim(scene, catalog);
  sim.prepare();
  for (int k = 0; k < warmup; ++k) sim.step();
  for (auto _ : st) sim.step();
  const double n = static_cast<double>(sim.world().particles.n);
  st.counters["particles"] = n;
  st.counters["particle_steps_per_s"] = benchmark::Counter(n * st.iterations(), benchmark::Counter::kIsRate);
  const auto& C = sim.world().contacts;
  if (C.size() == 0) return;
  std::size_t touching = 0;
  for (double o : C.overlap) touching += o > 0;
  st.counters["candidates_per_particle"] = C.size() / n;
  st.counters["touching_per_particle"] = touching / n;
}

}  // namespace fracdem::bench
