// Time step of 10 000 polygons in contact (issue 4, docs/performance.md):
// random_polygons (100 × 100 Voronoi cells of jittered sites, jitter 0.8) with
// shrink 1, so the cells tile a 1 m × 1 m box exactly and every neighbour pair
// is a candidate; gravity, a floor and two side walls (half-planes) compress the
// pack, and polygon_overlap (CGAL-clipped overlap, normal damping, Coulomb
// friction with the tangential spring) carries the load. 1000 untimed steps
// first: the weight has loaded every contact of the pack by then (the top rows
// have settled onto the ones below). Velocity Verlet; 1 and 2 threads.
// Counter particle_steps_per_s = particles × steps / second; also candidate and
// touching pairs per particle.
// Run in Release: build/release/bin/bench_polygons_step

#include "bench_scene.hpp"

namespace {

std::string scene_text() {
  const std::string wall = ", E: 1.0e7, nu: 0, gamma_n: 2000, mu: 0.5, gamma_t: 2000, kt_ratio: 0.5}\n";
  return "fracdem: 1\nseed: 5\n"
         "model: {type: random_polygons, nx: 100, ny: 100, spacing: 0.01, density: 2500, jitter: 0.8, shrink: 1.0}\n"
         "contacts: [{type: polygon_overlap, E: 1.0e7, gamma_n: 2000, mu: 0.5, gamma_t: 2000, kt_ratio: 0.5}]\n"
         "walls:\n"
         "  - {type: half_plane, point: [0, 0], normal: [0, 1]" + wall +
         "  - {type: half_plane, point: [0, 0], normal: [1, 0]" + wall +
         "  - {type: half_plane, point: [1, 0], normal: [-1, 0]" + wall +
         "neighbors: {skin: 1.0e-4}\n"
         "gravity: {g: [0, -9.81]}\n"
         "integrator: {type: velocity_verlet, dt: 1.0e-5}\n"
         "stop: {max_steps: 1000000000}\n";
}

void polygons(benchmark::State& st) { fracdem::bench::time_steps(st, scene_text(), static_cast<int>(st.range(0)), 1000); }

}  // namespace

BENCHMARK(polygons)->Name("verlet_polygon_overlap_friction_10k")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
