// Time step of a Timoshenko beam square lattice (issue 3, docs/performance.md):
// 200 × 200 = 40k and 400 × 400 = 160k nodes, velocity Verlet and Gear5, with
// and without the strain_rotation check (theta_max given, so the rotation term
// is evaluated for every beam). Counter particle_steps_per_s = nodes × steps / second.
// Run in Release: build/release/bin/bench_beam_step

#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "bench_scene.hpp"

namespace {

std::string scene_text(int side, const std::string& integrator, bool fracture) {
  // Node mass 1, inertia 1/6; E = 1, width 0.2: axial stiffness 0.2, ω_max Δt ≈ 0.1 for
  // the axial modes and less for bending, stable for both integrators.
  std::string s =
      "fracdem: 1\nseed: 1\n"
      "model: {type: square_lattice, nx: " + std::to_string(side) + ", ny: " + std::to_string(side) +
      ", spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.2}]\n"
      "integrator: {type: " + integrator + ", dt: 0.1}\n"
      "loading: [{type: velocity, group: {x_below: 0.5}, v: [-1.0e-3, 0], dofs: x},\n"
      "          {type: velocity, group: {x_above: " + std::to_string(side - 1.5) + "}, v: [1.0e-3, 0], dofs: x}]\n"
      "stop: {max_steps: 1000000000}\n";
  // Thresholds no beam reaches: both terms are evaluated every step, nothing breaks.
  if (fracture) s += "fracture: [{type: strain_rotation, eps_max: 10.0, theta_max: 10.0}]\n";
  return s;
}

void run(benchmark::State& st, const std::string& integrator, bool fracture) {
  fracdem::bench::time_steps(st, scene_text(static_cast<int>(st.range(0)), integrator, fracture),
                             static_cast<int>(st.range(1)));
}

}  // namespace

BENCHMARK_CAPTURE(run, verlet_beams, std::string("velocity_verlet"), false)->Apply(fracdem::bench::lattice_sizes_and_threads);
BENCHMARK_CAPTURE(run, verlet_beams_fracture, std::string("velocity_verlet"), true)->Apply(fracdem::bench::lattice_sizes_and_threads);
BENCHMARK_CAPTURE(run, gear5_beams, std::string("gear5"), false)->Apply(fracdem::bench::lattice_sizes_and_threads);
BENCHMARK_CAPTURE(run, gear5_beams_fracture, std::string("gear5"), true)->Apply(fracdem::bench::lattice_sizes_and_threads);

BENCHMARK_MAIN();
