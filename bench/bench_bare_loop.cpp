// Baseline for bench_lattice_step: the same Verlet step of the same central-spring
// triangular lattice written as a bare loop over plain arrays, with no plugins,
// no scene, no stages. Two variants: per-bond force slots gathered per particle
// (what fracdem does, deterministic) and direct scatter into the particle forces
// (fastest serial form, order-dependent under threads). The ratio of
// bench_lattice_step to these is the cost of the framework (docs/performance.md).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

struct Lattice {
  std::size_t n = 0;
  std::vector<double> x, y, vx, vy, fx, fy, im;
  std::vector<std::uint32_t> i, j, off, adj;
  std::vector<double> l0, k, bfx, bfy, strain;

  explicit Lattice(int side) {
    const double pitch = std::sqrt(3.0) / 2;
    n = static_cast<std::size_t>(side) * side;
    for (auto* c : {&x, &y, &vx, &vy, &fx, &fy, &im}) c->assign(n, 0.0);
    for (int r = 0; r < side; ++r)
      for (int c = 0; c < side; ++c) {
        const std::size_t p = static_cast<std::size_t>(r) * side + c;
        x[p] = c + (r % 2 ? 0.5 : 0.0);
        y[p] = r * pitch;
        im[p] = (c == 0 || c == side - 1) ? 0.0 : 1.0;  // clamped ends, as the loading does
        if (c == side - 1) vx[p] = 1e-3;
      }
    auto add = [&](std::size_t a, std::size_t b) {
      i.push_back(static_cast<std::uint32_t>(a));
      j.push_back(static_cast<std::uint32_t>(b));
    };
    for (int r = 0; r < side; ++r)
      for (int c = 0; c < side; ++c) {
        const std::size_t p = static_cast<std::size_t>(r) * side + c;
        if (c + 1 < side) add(p, p + 1);
        if (r + 1 >= side) continue;
        const int left = (r % 2) ? c : c - 1;
        if (left >= 0) add(p, static_cast<std::size_t>(r + 1) * side + left);
        if (left + 1 < side) add(p, static_cast<std::size_t>(r + 1) * side + left + 1);
      }
    const std::size_t m = i.size();
    l0.resize(m);
    k.assign(m, 1.0);
    bfx.assign(m, 0.0);
    bfy.assign(m, 0.0);
    strain.assign(m, 0.0);
    for (std::size_t b = 0; b < m; ++b) l0[b] = std::hypot(x[j[b]] - x[i[b]], y[j[b]] - y[i[b]]);
    off.assign(n + 1, 0);
    for (std::size_t b = 0; b < m; ++b) ++off[i[b] + 1], ++off[j[b] + 1];
    for (std::size_t p = 0; p < n; ++p) off[p + 1] += off[p];
    adj.resize(2 * m);
    std::vector<std::uint32_t> fill(off.begin(), off.end() - 1);
    for (std::size_t b = 0; b < m; ++b) {
      adj[fill[i[b]]++] = static_cast<std::uint32_t>(b << 1);
      adj[fill[j[b]]++] = static_cast<std::uint32_t>((b << 1) | 1u);
    }
  }

  void kick_drift(double h) {
    for (std::size_t p = 0; p < n; ++p) {
      vx[p] += 0.5 * h * fx[p] * im[p];
      vy[p] += 0.5 * h * fy[p] * im[p];
      x[p] += h * vx[p];
      y[p] += h * vy[p];
    }
  }
  void kick(double h) {
    for (std::size_t p = 0; p < n; ++p) {
      vx[p] += 0.5 * h * fx[p] * im[p];
      vy[p] += 0.5 * h * fy[p] * im[p];
    }
  }

  void forces_gathered() {
    const std::size_t m = i.size();
    for (std::size_t b = 0; b < m; ++b) {
      const double dx = x[j[b]] - x[i[b]], dy = y[j[b]] - y[i[b]];
      const double l = std::sqrt(dx * dx + dy * dy);
      strain[b] = (l - l0[b]) / l0[b];
      const double s = k[b] * (l - l0[b]) / l;
      bfx[b] = s * dx;
      bfy[b] = s * dy;
    }
    for (std::size_t p = 0; p < n; ++p) {
      double sx = 0, sy = 0;
      for (std::uint32_t q = off[p]; q < off[p + 1]; ++q) {
        const std::uint32_t e = adj[q];
        const double sg = (e & 1u) ? -1.0 : 1.0;
        sx += sg * bfx[e >> 1];
        sy += sg * bfy[e >> 1];
      }
      fx[p] = sx;
      fy[p] = sy;
    }
  }

  void forces_scatter() {
    std::fill(fx.begin(), fx.end(), 0.0);
    std::fill(fy.begin(), fy.end(), 0.0);
    const std::size_t m = i.size();
    for (std::size_t b = 0; b < m; ++b) {
      const double dx = x[j[b]] - x[i[b]], dy = y[j[b]] - y[i[b]];
      const double l = std::sqrt(dx * dx + dy * dy);
      strain[b] = (l - l0[b]) / l0[b];
      const double s = k[b] * (l - l0[b]) / l;
      fx[i[b]] += s * dx;
      fy[i[b]] += s * dy;
      fx[j[b]] -= s * dx;
      fy[j[b]] -= s * dy;
    }
  }
};

template <bool Gathered>
void bare_verlet(benchmark::State& st) {
  Lattice L(static_cast<int>(st.range(0)));
  const double h = 0.05;
  for (auto _ : st) {
    L.kick_drift(h);
    if (Gathered) L.forces_gathered();
    else L.forces_scatter();
    L.kick(h);
    benchmark::DoNotOptimize(L.fx.data());
  }
  st.counters["particles"] = static_cast<double>(L.n);
  st.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(L.n) * st.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_TEMPLATE(bare_verlet, true)->Name("bare_verlet_gathered")->Arg(200)->Arg(400)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(bare_verlet, false)->Name("bare_verlet_scatter")->Arg(200)->Arg(400)->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
