// Time step of a central-spring triangular lattice (issue 2, docs/performance.md):
// 40k and 160k particles, velocity Verlet and Gear5, with and without the
// fracture check. Counter particle_steps_per_s = particles × steps / second.
// Run in Release: build/release/bin/bench_lattice_step

#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "bench_scene.hpp"

namespace {

std::string scene_text(int side, const std::string& integrator, bool fracture) {
  std::string s =
      "fracdem: 1\nseed: 1\n"
      "model: {type: triangular_lattice, nx: " + std::to_string(side) + ", ny: " + std::to_string(side) +
      ", spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
      "bonds: [{type: central_spring, k: 1.0}]\n"
      "integrator: {type: " + integrator + ", dt: 0.05}\n"
      "loading: [{type: velocity, group: {x_below: 0.25}, v: [-1.0e-3, 0], dofs: x},\n"
      "          {type: velocity, group: {x_above: " + std::to_string(side - 1.0) + "}, v: [1.0e-3, 0], dofs: x}]\n"
      "stop: {max_steps: 1000000000}\n";
  // A threshold no bond reaches: the check runs every step, nothing breaks.
  if (fracture) s += "fracture: [{type: strain_rotation, eps_max: 10.0}]\n";
  return s;
}

void run(benchmark::State& st, const std::string& integrator, bool fracture) {
  fracdem::bench::time_steps(st, scene_text(static_cast<int>(st.range(0)), integrator, fracture),
                             static_cast<int>(st.range(1)));
}

}  // namespace

BENCHMARK_CAPTURE(run, verlet_springs, std::string("velocity_verlet"), false)->Apply(fracdem::bench::lattice_sizes_and_threads);
BENCHMARK_CAPTURE(run, verlet_springs_fracture, std::string("velocity_verlet"), true)->Apply(fracdem::bench::lattice_sizes_and_threads);
BENCHMARK_CAPTURE(run, gear5_springs, std::string("gear5"), false)->Apply(fracdem::bench::lattice_sizes_and_threads);
BENCHMARK_CAPTURE(run, gear5_springs_fracture, std::string("gear5"), true)->Apply(fracdem::bench::lattice_sizes_and_threads);

BENCHMARK_MAIN();
