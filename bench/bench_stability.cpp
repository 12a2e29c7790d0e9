// Stability bench (issue 5, docs/accuracy.md "Stability"): what the integrators
// really tolerate, measured through the ordinary loader and plugin libraries.
//
//  1. limits: the largest stable ωΔt of each integrator on a harmonic oscillator
//     (ω = √(k/m) exactly) and on a triangular spring lattice (ω_max from the
//     kernel's Simulation::highest_mode()), by bisection on Δt, against the
//     spectral radius of each scheme's amplification matrix;
//  2. drift: energy of an undamped lattice over many steps at ω_max Δt = 0.3;
//  3. stress: stiffness ratios 1e6, a mass ratio 1e4 and Hertz disks touching
//     at δ = 1e-12 r, each at 0.2 and 1.5 times its critical step, which must
//     run stably or stop with the kernel's message, never end in NaN silently.
//
// Writes limits.csv, growth.csv, drift.csv, drift_series.csv and stress.csv
// into --out (default bench_results/stability) and a summary to stdout.
// --quick shortens every run (the ctest test); --check turns the acceptance
// figures into the exit status.
//
//   bench_stability [--quick] [--check] [--verbose] [--out DIR] [--integrators a,b,...]
// (--verbose: a line on standard error as each stress run starts)

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fracdem/random.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace {

using fracdem::PluginCatalog;
using fracdem::Simulation;
using fracdem::World;

constexpr double kTwoPi = 6.283185307179586;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// ---------------------------------------------------------------------------
// Theory: the schemes' amplification matrices on x'' = -ω² x.
//
// One step of each scheme on the scalar oscillator, ω = 1 and h = ωΔt, written
// from the formulas of docs/physics.md rather than taken from the plugins, so
// the measurement compares each plugin with the scheme it claims to be.
// Returns false for a scheme this bench has no model of.
bool model_step(const std::string& type, double c0, double h, double* r) {
  if (type == "velocity_verlet") {  // r = (x, v)
    r[1] -= 0.5 * h * r[0];
    r[0] += h * r[1];
    r[1] -= 0.5 * h * r[0];
    return true;
  }
  if (type == "leapfrog") {  // r = (x_n, v_{n-1/2}): kick, then drift
    r[1] -= h * r[0];
    r[0] += h * r[1];
    return true;
  }
  if (type == "gear5") {  // r_k = h^k/k! d^k x/dt^k, k = 0..5
    static const int C[6][6] = {{1, 1, 1, 1, 1, 1},  {0, 1, 2, 3, 4, 5}, {0, 0, 1, 3, 6, 10},
                                {0, 0, 0, 1, 4, 10}, {0, 0, 0, 0, 1, 5}, {0, 0, 0, 0, 0, 1}};
    const double c[6] = {c0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
    double p[6];
    for (int k = 0; k < 6; ++k) {
      p[k] = 0;
      for (int j = k; j < 6; ++j) p[k] += C[k][j] * r[j];
    }
    const double d = -0.5 * h * h * p[0] - p[2];  // a Δt²/2 - r2^p with a = -x
    for (int k = 0; k < 6; ++k) r[k] = p[k] + c[k] * d;
    return true;
  }
  return false;
}

// ln of the spectral radius of the amplification matrix A(h), per step:
// ln ρ = lim ln‖A^(2^k)‖ / 2^k, by repeated squaring with renormalisation.
// 2^55 steps leave an error of ln(cond)/2^55, far below the 1e-10 the limits
// are judged at, and need no eigenvalue solver for a non-symmetric matrix.
double theory_log_rho(const std::string& type, double c0, double h) {
  const int n = type == "gear5" ? 6 : 2;
  std::vector<double> A(n * n), B(n * n);
  for (int j = 0; j < n; ++j) {
    double r[6] = {0, 0, 0, 0, 0, 0};
    r[j] = 1;
    if (!model_step(type, c0, h, r)) return NAN;
    for (int i = 0; i < n; ++i) A[i * n + j] = r[i];
  }
  auto renorm = [&](std::vector<double>& M) {
    double s = 0;
    for (double v : M) s = std::max(s, std::fabs(v));
    for (double& v : M) v /= s;
    return std::log(s);
  };
  double L = renorm(A), pw = 1;
  for (int k = 0; k < 55; ++k) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0;
        for (int m = 0; m < n; ++m) s += A[i * n + m] * A[m * n + j];
        B[i * n + j] = s;
      }
    A.swap(B);
    L = 2 * L + renorm(A);
    pw *= 2;
  }
  return L / pw;
}

// The largest h with ρ(A(h)) − 1 ≤ 1e-10 per step: an energy growth of e in
// 5e9 steps, beyond any run. 0 when the scheme exceeds that already at
// h = 1e-3; NaN for a scheme without a model.
constexpr double kTheoryGrowth = 1e-10;
double theory_limit(const std::string& type, double c0) {
  auto unstable = [&](double h) { return std::expm1(theory_log_rho(type, c0, h)) > kTheoryGrowth; };
  if (std::isnan(theory_log_rho(type, c0, 0.1))) return NAN;
  double lo = 1e-3, hi = 4.0;
  if (unstable(lo)) return 0.0;
  if (!unstable(hi)) return hi;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (unstable(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------------------
// Scenes and the integrators under test.

struct Integ {
  std::string label;  // as written in the CSV
  std::string type;   // plugin name
  std::string extra;  // more keys of the integrator block, e.g. ", c0: 0.15"
  double c0 = 0;      // gear5 only
  double theory = NAN;
};

std::string integ_block(const Integ& I, double dt) {
  return "integrator: {type: " + I.type + ", dt: " + num(dt) + I.extra + "}\n";
}

struct Built {
  std::unique_ptr<fracdem::Scene> scene;
  std::unique_ptr<Simulation> sim;
  std::string error;  // the loader's diagnostics or the build error
};

Built build(PluginCatalog& cat, const std::string& text) {
  Built b;
  fracdem::Diagnostics diag;
  fracdem::Scene s = fracdem::load_scene_text(text, "bench-stability", {}, cat, diag);
  if (!diag.empty()) {
    b.error = diag.format();
    return b;
  }
  b.scene = std::make_unique<fracdem::Scene>(std::move(s));
  try {
    b.sim = std::make_unique<Simulation>(*b.scene, cat);
  } catch (const std::exception& e) {
    b.error = e.what();
  }
  return b;
}

Built build_or_die(PluginCatalog& cat, const std::string& text) {
  Built b = build(cat, text);
  if (!b.sim) {
    std::fprintf(stderr, "bench_stability: scene does not build:\n%s\n%s\n", b.error.c_str(), text.c_str());
    std::exit(2);
  }
  return b;
}

double energy(const Simulation& s) { return s.kinetic_energy() + s.potential_energy(); }

// Every column the guards look at, checked by the bench itself after a run.
bool state_finite(const World& w) {
  const auto& P = w.particles;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (!std::isfinite(P.x[p]) || !std::isfinite(P.y[p]) || !std::isfinite(P.vx[p]) || !std::isfinite(P.vy[p]) ||
        !std::isfinite(P.fx[p]) || !std::isfinite(P.fy[p]))
      return false;
    if (P.has_rotations && (!std::isfinite(P.theta[p]) || !std::isfinite(P.omega[p]) || !std::isfinite(P.torque[p])))
      return false;
  }
  return true;
}

// The oscillator of tests/physics/test_integrators.cpp: particle 1 (mass 1) on
// a spring k = 1 to particle 0, clamped by a velocity loading; ω = 1 exactly.
// The motion stays on the spring's axis, where the spring is linear.
std::string oscillator(const std::string& integrator_block) {
  return "fracdem: 1\n"
         "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: 1.0, radius: 0.1, density: 31.830988618379067}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n" +
         integrator_block +
         "loading: [{type: velocity, group: {x_below: 0.5}, v: [0, 0]}]\n"
         "stop: {max_steps: 1000000000}\n";
}
constexpr double kOscAmplitude = 0.01;

// A free n × n triangular lattice of central springs, spacing 1, mass 1, k = 1:
// the bulk ω_max is √6 (docs/physics.md "Time step of a spring lattice").
std::string lattice(int n, const std::string& integrator_block,
                    const std::string& stop = "stop: {max_steps: 1000000000}\n") {
  return "fracdem: 1\nseed: 11\n"
         "model: {type: triangular_lattice, nx: " +
         std::to_string(n) + ", ny: " + std::to_string(n) +
         ", spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n" +
         integrator_block + stop;
}
constexpr int kLatticeSide = 10;

// Random displacement of every free component, uniform in ±amplitude, from
// the counter-based generator: the same state on every run.
void random_displacement(World& w, double amplitude, std::uint64_t seed) {
  auto& P = w.particles;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (P.inv_mass_x[p] != 0) P.x[p] += amplitude * (2 * fracdem::uniform01(seed, p, 0) - 1);
    if (P.inv_mass_y[p] != 0) P.y[p] += amplitude * (2 * fracdem::uniform01(seed, p, 1) - 1);
  }
}

// The top of the spectrum of a prepared spring scene, by a longer power
// iteration than the kernel's 40 steps: ω and the displacement shape
// (largest component 1) of the fastest mode. The shape is the initial state
// of the lattice limit runs: with the energy in the fastest modes, a growth
// of their amplitude shows in the total energy at once instead of being
// hidden under the slow modes. Positions and forces are restored.
struct TopMode {
  double omega = 0;
  std::vector<double> dx, dy;
};
TopMode top_mode(Simulation& sim, int iterations) {
  auto& P = sim.world().particles;
  const std::size_t n = P.n;
  const std::vector<double> x0 = P.x, y0 = P.y, fx0 = P.fx, fy0 = P.fy;
  std::vector<double> qx(n), qy(n), sx(n), sy(n);
  for (std::size_t p = 0; p < n; ++p) {
    sx[p] = std::sqrt(P.inv_mass_x[p]);
    sy[p] = std::sqrt(P.inv_mass_y[p]);
    qx[p] = sx[p] != 0 ? 2 * fracdem::uniform01(5, p, 0) - 1 : 0;
    qy[p] = sy[p] != 0 ? 2 * fracdem::uniform01(5, p, 1) - 1 : 0;
  }
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    double s = 0, umax = 0;
    for (std::size_t p = 0; p < n; ++p) s += qx[p] * qx[p] + qy[p] * qy[p];
    s = std::sqrt(s);
    for (std::size_t p = 0; p < n; ++p) {
      qx[p] /= s, qy[p] /= s;
      umax = std::max({umax, std::fabs(qx[p] * sx[p]), std::fabs(qy[p] * sy[p])});
    }
    const double eps = 1e-7 / umax;  // largest displacement 1e-7 of the unit spacing
    for (std::size_t p = 0; p < n; ++p) P.x[p] = x0[p] + eps * sx[p] * qx[p], P.y[p] = y0[p] + eps * sy[p] * qy[p];
    sim.compute_forces();
    double rq = 0;
    for (std::size_t p = 0; p < n; ++p) {
      const double kx = -(P.fx[p] - fx0[p]) * sx[p] / eps, ky = -(P.fy[p] - fy0[p]) * sy[p] / eps;
      rq += qx[p] * kx + qy[p] * ky;
      qx[p] = kx, qy[p] = ky;
    }
    lambda = rq;
  }
  P.x = x0, P.y = y0;
  sim.compute_forces();
  TopMode m;
  m.omega = std::sqrt(std::max(lambda, 0.0));
  m.dx.resize(n), m.dy.resize(n);
  double dmax = 0;
  for (std::size_t p = 0; p < n; ++p) {
    m.dx[p] = sx[p] * qx[p], m.dy[p] = sy[p] * qy[p];
    dmax = std::max({dmax, std::fabs(m.dx[p]), std::fabs(m.dy[p])});
  }
  for (std::size_t p = 0; p < n; ++p) m.dx[p] /= dmax, m.dy[p] /= dmax;
  return m;
}

// ---------------------------------------------------------------------------
// 1. Stability limits by bisection.

// One trial at step dt for `steps` steps from the state `init` sets up.
// Unstable: the energy turns non-finite or exceeds 1e4 E0, or the largest
// energy of the last tenth of the run exceeds that of the first tenth by more
// than 0.1 %. The window comparison sees a slow exponential growth long before
// it reaches any fixed factor (Gear just past its limit gains ~1e-7 per step),
// and does not mistake Verlet's bounded energy oscillation for one: the
// largest value of a bounded quasi-periodic signal over a window of
// hundreds of periods is the same in both windows.
struct Trial {
  bool stable = false;
  long steps = 0;
};
Trial trial(PluginCatalog& cat, const std::function<std::string(double)>& text, const std::function<void(World&)>& init,
            double dt, long steps) {
  Built b = build_or_die(cat, text(dt));
  Simulation& sim = *b.sim;
  init(sim.world());
  sim.prepare();
  const double e0 = energy(sim);
  const long window = std::max(1L, steps / 10);
  double first = e0, last = 0;
  Trial t;
  for (long s = 1; s <= steps; ++s) {
    sim.step();
    const double e = energy(sim);
    if (!std::isfinite(e) || e > 1e4 * e0) {
      t.steps = s;
      return t;
    }
    if (s <= window) first = std::max(first, e);
    if (s > steps - window) last = std::max(last, e);
  }
  t.steps = steps;
  t.stable = last <= 1.001 * first;
  return t;
}

struct LimitRow {
  std::string system, integrator;
  double omega_kernel = 0, omega_ref = 0;  // highest_mode() and the reference ω the limit is in
  double theory = NAN, measured = NAN, lo = NAN, hi = NAN;
  double periods = 0;
  int trials = 0;
  std::string note;
};

// Bisection on x = ω Δt between a stable lo and an unstable hi, started from
// the theory where there is one; the run lasts `periods` periods of ω.
LimitRow bisect(PluginCatalog& cat, const Integ& I, const std::function<std::string(const std::string&)>& scene,
                const std::function<void(World&)>& init, double omega, double periods, double rel_tol) {
  LimitRow r;
  r.integrator = I.label;
  r.omega_ref = omega;
  r.theory = I.theory;
  r.periods = periods;
  auto stable = [&](double x) {
    ++r.trials;
    const double dt = x / omega;
    const long steps = static_cast<long>(std::ceil(periods * kTwoPi / x));
    return trial(
               cat, [&](double d) { return scene(integ_block(I, d)); }, init, dt, steps)
        .stable;
  };
  double lo = std::isfinite(I.theory) && I.theory > 0 ? 0.5 * I.theory : 0.05;
  double hi = std::isfinite(I.theory) && I.theory > 0 ? 2.0 * I.theory : 4.0;
  for (int k = 0; k < 8 && !stable(lo); ++k) lo *= 0.5;
  for (int k = 0; k < 4 && stable(hi); ++k) hi *= 2.0;
  while (hi - lo > rel_tol * lo) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  r.lo = lo, r.hi = hi, r.measured = 0.5 * (lo + hi);
  return r;
}

// Measured growth per step at ω Δt = h on the oscillator: the least-squares
// slope of ln E against the step, halved (E ∝ |λ|^(2n)), i.e. |λ| − 1.
struct GrowthRow {
  std::string integrator;
  double h = 0, theory = NAN, measured = NAN;
  long steps = 0;
};
GrowthRow growth(PluginCatalog& cat, const Integ& I, double h, long steps) {
  GrowthRow g;
  g.integrator = I.label;
  g.h = h;
  g.steps = steps;
  g.theory = std::expm1(theory_log_rho(I.type, I.c0, h));
  Built b = build_or_die(cat, oscillator(integ_block(I, h)));
  Simulation& sim = *b.sim;
  auto& P = sim.world().particles;
  P.x[1] = P.x0[1] + kOscAmplitude;
  sim.prepare();
  double sn = 0, sl = 0, snn = 0, snl = 0, cnt = 0;
  for (long s = 0; s <= steps; ++s) {
    if (s > 0) sim.step();
    if (s % 10) continue;
    const double n = static_cast<double>(s), l = std::log(energy(sim));
    sn += n, sl += l, snn += n * n, snl += n * l, cnt += 1;
  }
  g.measured = 0.5 * (cnt * snl - sn * sl) / (cnt * snn - sn * sn);
  return g;
}

// ---------------------------------------------------------------------------
// 2. Energy drift of an undamped lattice.

struct DriftRow {
  std::string integrator;
  long steps = 0;
  double omega_dt = 0, e0 = 0, max_dev = 0, slope_rel = 0, trend_rel = 0, band = 0, final_rel = 0;
  std::vector<std::pair<long, double>> series;  // (step, E/E0 - 1) every series_every steps
};
DriftRow drift(PluginCatalog& cat, const Integ& I, double omega, double omega_dt, long steps, long series_every) {
  DriftRow d;
  d.integrator = I.label;
  d.steps = steps;
  d.omega_dt = omega_dt;
  const double dt = omega_dt / omega;
  Built b = build_or_die(cat, lattice(kLatticeSide, integ_block(I, dt)));
  Simulation& sim = *b.sim;
  random_displacement(sim.world(), 1e-3, 23);
  sim.prepare();
  d.e0 = energy(sim);
  const long every = 10;
  std::vector<double> t, e;
  t.reserve(steps / every + 1), e.reserve(steps / every + 1);
  for (long s = 0; s <= steps; ++s) {
    if (s > 0) sim.step();
    if (s % every) continue;
    const double en = energy(sim);
    t.push_back(s * dt), e.push_back(en);
    d.max_dev = std::max(d.max_dev, std::fabs(en - d.e0) / d.e0);
    if (s % series_every == 0) d.series.emplace_back(s, en / d.e0 - 1);
  }
  double st = 0, se = 0, stt = 0, ste = 0;
  const double m = static_cast<double>(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) st += t[k], se += e[k], stt += t[k] * t[k], ste += t[k] * e[k];
  const double slope = (m * ste - st * se) / (m * stt - st * st), icpt = (se - slope * st) / m;
  for (std::size_t k = 0; k < t.size(); ++k) d.band = std::max(d.band, std::fabs(e[k] - icpt - slope * t[k]) / d.e0);
  d.slope_rel = slope / d.e0;
  d.trend_rel = slope * t.back() / d.e0;
  d.final_rel = e.back() / d.e0 - 1;
  return d;
}

// ---------------------------------------------------------------------------
// 3. Stress scenes.

struct StressScene {
  std::string name, what;
  std::function<std::string(const std::string&)> text;  // from the integrator block
  std::function<void(World&)> init;                     // before prepare()
  // After a completed run: "" when the final state is what a stable run gives,
  // else what is wrong with it (energy grown, disks passed through each other).
  std::function<std::string(Simulation&, double e0)> judge;
  // ω_max the kernel's estimate should find, from an independent source, at
  // the prepared initial state: the 3000-step power iteration for springs,
  // the Hertz tangent stiffness 2 E* √(R* δ) at the initial overlap for disks.
  std::function<double(Simulation&)> reference;
  std::string reference_what;
  bool conservative = false;  // undamped, unloaded: the energy must stay near E0
};

// An undamped, unloaded scene keeps its energy to a few per cent (Verlet,
// leapfrog) or loses some (Gear): half as much again is growth.
std::string judge_energy(Simulation& s, double e0) {
  const double e = energy(s);
  if (e > 1.5 * e0) return "energy grew by " + fmt("%.3g", e / e0) + " without any guard";
  return "";
}

struct StressRow {
  std::string scene, integrator, mode;
  double factor = 0, omega = 0, omega_ref = 0, limit = 0, dt = 0, kernel_critical = 0, omega_dt = 0, final_dt = 0;
  double energy_ratio = NAN;  // E at the end over E0 (kinetic + potential; gravity's work not counted)
  std::int64_t steps = 0;
  std::string warning, outcome, message, judged;
  bool clear = true;  // a stop message names the step and the particle
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, check = false, verbose = false;
  std::string out = "bench_results/stability";
  std::vector<std::string> names;
  bool names_given = false;
  for (int a = 1; a < argc; ++a) {
    std::string s = argv[a];
    auto value = [&](const std::string& key) -> std::string {
      if (s.rfind(key + "=", 0) == 0) return s.substr(key.size() + 1);
      if (a + 1 >= argc) {
        std::fprintf(stderr, "bench_stability: %s needs a value\n", key.c_str());
        std::exit(1);
      }
      return argv[++a];
    };
    if (s == "--quick")
      quick = true;
    else if (s == "--check")
      check = true;
    else if (s == "--verbose")
      verbose = true;
    else if (s == "--out" || s.rfind("--out=", 0) == 0)
      out = value("--out");
    else if (s == "--integrators" || s.rfind("--integrators=", 0) == 0) {
      names_given = true;
      std::stringstream ss(value("--integrators"));
      for (std::string n; std::getline(ss, n, ',');)
        if (!n.empty()) names.push_back(n);
    } else if (s == "--help" || s == "-h") {
      std::printf("usage: bench_stability [--quick] [--check] [--verbose] [--out DIR] [--integrators a,b,...]\n");
      return 0;
    } else {
      std::fprintf(stderr, "bench_stability: unknown option '%s' (see --help)\n", s.c_str());
      return 1;
    }
  }
  omp_set_num_threads(1);
  std::filesystem::create_directories(out);

  PluginCatalog cat;
  const std::vector<std::string> available = cat.available("integrator");
  if (!names_given) names = available;
  std::vector<std::string> notes;
  std::vector<Integ> integs;
  for (const auto& n : names) {
    if (std::find(available.begin(), available.end(), n) == available.end()) {
      notes.push_back("integrator '" + n + "' is not in the plugin catalog: skipped");
      continue;
    }
    if (n == "gear5") {
      integs.push_back({"gear5(c0=3/16)", "gear5", "", 3.0 / 16.0});
      integs.push_back({"gear5(c0=3/20)", "gear5", ", c0: 0.15", 0.15});
    } else {
      integs.push_back({n, n, ""});
    }
  }
  for (auto& I : integs) {
    I.theory = theory_limit(I.type, I.c0);
    if (std::isnan(I.theory)) notes.push_back(I.label + ": no amplification-matrix model in this bench, no theory");
  }
  const Integ* verlet = nullptr;
  for (auto& I : integs)
    if (I.type == "velocity_verlet") verlet = &I;

  std::printf("fracdem stability bench%s, output in %s\n", quick ? " (quick)" : "", out.c_str());
  for (auto& n : notes) std::printf("note: %s\n", n.c_str());

  // ---- 1. limits ----------------------------------------------------------
  const double osc_periods = 2000, lat_periods = quick ? 200 : 2000;
  const double osc_tol = 2e-4, lat_tol = quick ? 2e-3 : 2e-4;
  std::vector<LimitRow> limits;
  double osc_omega_kernel = 0;
  {
    Built b =
        build_or_die(cat, oscillator(integ_block(integs.empty() ? Integ{"", "velocity_verlet", ""} : integs[0], 0.1)));
    b.sim->world().particles.x[1] += kOscAmplitude;
    b.sim->prepare();
    osc_omega_kernel = b.sim->highest_mode().omega_max;
  }
  const double osc_omega = 1.0;  // √(k/m) with k = 1, m = 1 (density 1/(π 0.1²))
  auto osc_init = [](World& w) { w.particles.x[1] = w.particles.x0[1] + kOscAmplitude; };
  for (auto& I : integs) {
    LimitRow r = bisect(cat, I, oscillator, osc_init, osc_omega, osc_periods, osc_tol);
    r.system = "oscillator";
    r.omega_kernel = osc_omega_kernel;
    if (I.type == "gear5" && I.c0 != 3.0 / 16.0)
      r.note =
          "|lambda| > 1 at every omega dt > 0: theory is where |lambda|-1 reaches 1e-10 per step, measured "
          "where this run length detects the growth";
    limits.push_back(r);
  }
  double lat_omega_kernel = 0;
  TopMode mode;
  {
    Built b = build_or_die(
        cat, lattice(kLatticeSide, integ_block(integs.empty() ? Integ{"", "velocity_verlet", ""} : integs[0], 0.01)));
    b.sim->prepare();
    lat_omega_kernel = b.sim->highest_mode().omega_max;
    mode = top_mode(*b.sim, 3000);
  }
  auto lat_init = [&](World& w) {
    auto& P = w.particles;
    for (std::size_t p = 0; p < P.n; ++p) P.x[p] += 1e-4 * mode.dx[p], P.y[p] += 1e-4 * mode.dy[p];
  };
  auto lat_scene = [](const std::string& blk) { return lattice(kLatticeSide, blk); };
  for (auto& I : integs) {
    LimitRow r = bisect(cat, I, lat_scene, lat_init, lat_omega_kernel, lat_periods, lat_tol);
    r.system = "triangular_lattice_" + std::to_string(kLatticeSide) + "x" + std::to_string(kLatticeSide);
    r.omega_kernel = lat_omega_kernel;
    r.note = "omega_ref = highest_mode(); 3000-step power iteration gives " + fmt("%.6g", mode.omega) +
             ", limit in its units " + fmt("%.4g", r.measured * mode.omega / lat_omega_kernel);
    limits.push_back(r);
  }
  {
    std::ofstream f(out + "/limits.csv");
    f << "system,integrator,omega_kernel,omega_ref,theory_limit,measured_limit,bracket_lo,bracket_hi,rel_to_theory,"
         "periods,trials,note\n";
    for (auto& r : limits)
      f << r.system << "," << r.integrator << "," << num(r.omega_kernel) << "," << num(r.omega_ref) << ","
        << num(r.theory) << "," << num(r.measured) << "," << num(r.lo) << "," << num(r.hi) << ","
        << num(r.measured / r.theory - 1) << "," << r.periods << "," << r.trials << ",\"" << r.note << "\"\n";
  }
  std::printf("\n1. stability limit omega*dt (bisection, %g periods on the oscillator, %g on the lattice)\n",
              osc_periods, lat_periods);
  std::printf("   oscillator: omega = sqrt(k/m) = 1, highest_mode() = %.9g\n", osc_omega_kernel);
  std::printf("   lattice %dx%d: highest_mode() = %.6g (bulk sqrt(6) = 2.449), 3000-step power iteration %.6g\n",
              kLatticeSide, kLatticeSide, lat_omega_kernel, mode.omega);
  std::printf("   %-28s %-16s %10s %10s %9s\n", "system", "integrator", "theory", "measured", "rel");
  for (auto& r : limits) {
    std::printf("   %-28s %-16s %10.4g %10.4g %+8.2f%%", r.system.c_str(), r.integrator.c_str(), r.theory, r.measured,
                100 * (r.measured / r.theory - 1));
    if (r.system != "oscillator")
      std::printf("   (%.4g in units of the 3000-step omega)", r.measured * mode.omega / r.omega_kernel);
    std::printf("\n");
  }
  std::printf(
      "   theory: the largest omega*dt with |lambda|-1 <= 1e-10 per step (amplification matrix). gear5 with\n"
      "   c0 = 3/20 has |lambda| > 1 at every omega*dt > 0 (|lambda|-1 ~ (omega*dt)^8): its two figures are\n"
      "   where that growth passes 1e-10 per step and where a run of this length detects it, not limits.\n");

  std::vector<GrowthRow> growths;
  for (auto& I : integs) growths.push_back(growth(cat, I, 0.1, quick ? 200000 : 1000000));
  {
    std::ofstream f(out + "/growth.csv");
    f << "integrator,omega_dt,steps,theory_rho_minus_1,measured_rho_minus_1\n";
    for (auto& g : growths)
      f << g.integrator << "," << num(g.h) << "," << g.steps << "," << num(g.theory) << "," << num(g.measured) << "\n";
  }
  std::printf("\n   growth per step |lambda|-1 on the oscillator at omega*dt = 0.1 (slope of ln E / 2)\n");
  for (auto& g : growths)
    std::printf("   %-16s theory %+.3e  measured %+.3e  (%ld steps)\n", g.integrator.c_str(), g.theory, g.measured,
                g.steps);

  // ---- 2. drift -----------------------------------------------------------
  const long drift_steps = quick ? 20000 : 1000000;
  double drift_omega = 0;
  {
    Built b = build_or_die(
        cat, lattice(kLatticeSide, integ_block(integs.empty() ? Integ{"", "velocity_verlet", ""} : integs[0], 0.01)));
    random_displacement(b.sim->world(), 1e-3, 23);
    b.sim->prepare();
    drift_omega = b.sim->highest_mode().omega_max;
  }
  std::vector<DriftRow> drifts;
  for (auto& I : integs) drifts.push_back(drift(cat, I, drift_omega, 0.3, drift_steps, quick ? 200 : 1000));
  {
    std::ofstream f(out + "/drift.csv");
    f << "integrator,steps,omega_max_dt,E0,max_rel_dev,trend_slope_rel_per_time,trend_over_run_rel,band_about_trend_"
         "rel,final_rel\n";
    for (auto& d : drifts)
      f << d.integrator << "," << d.steps << "," << num(d.omega_dt) << "," << num(d.e0) << "," << num(d.max_dev) << ","
        << num(d.slope_rel) << "," << num(d.trend_rel) << "," << num(d.band) << "," << num(d.final_rel) << "\n";
    std::ofstream g(out + "/drift_series.csv");
    g << "integrator,step,rel_energy_error\n";
    for (auto& d : drifts)
      for (auto& [s, v] : d.series) g << d.integrator << "," << s << "," << num(v) << "\n";
  }
  std::printf(
      "\n2. energy drift: %dx%d triangular lattice, random displacement 1e-3, omega_max*dt = 0.3 "
      "(omega_max = %.6g from highest_mode()), %ld steps\n",
      kLatticeSide, kLatticeSide, drift_omega, drift_steps);
  std::printf("   %-16s %12s %14s %14s %12s\n", "integrator", "max|E-E0|/E0", "trend/E0 (run)", "band about fit",
              "E_end/E0-1");
  for (auto& d : drifts)
    std::printf("   %-16s %12.3e %+14.3e %14.3e %+12.3e\n", d.integrator.c_str(), d.max_dev, d.trend_rel, d.band,
                d.final_rel);

  // ---- 3. stress ----------------------------------------------------------
  // Hertz pair: radius 0.5, mass 1 (density 1/(π 0.25)), E = 1e6, ν = 0.3:
  // E* = E / (2 (1 − ν²)), R* = 0.25. Touching at δ = 1e-12 r by the spacing.
  const double hr = 0.5, hE = 1e6, hnu = 0.3, delta0 = 1e-12 * hr;
  const double estar = hE / (2 * (1 - hnu * hnu)), rstar = 0.25;
  const std::string hertz_model = "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: " + num(2 * hr - delta0) +
                                  ", radius: " + num(hr) + ", density: " + num(1 / (M_PI * hr * hr)) + "}\n";
  const std::string hertz_law = "contacts: [{type: hertz_disk, E: " + num(hE) + ", nu: " + num(hnu);
  // Pressed by gravity g = 1 onto a clamped disk: F = m g = 1 at rest, so
  // δ_eq = (3 F / (4 E* √R*))^(2/3), with normal damping γ_n = 20 to settle.
  const double delta_eq = std::pow(3.0 / (4 * estar * std::sqrt(rstar)), 2.0 / 3.0);
  const long stress_steps = quick ? 4000 : 20000;
  const std::string stop = "stop: {max_steps: " + std::to_string(stress_steps) + "}\n";
  auto spring_reference = [](Simulation& s) { return top_mode(s, 3000).omega; };
  const std::string spring_what = "3000-step power iteration";
  // Tangent stiffness of the pair at its overlap over the effective mass
  // (0.5 for two free disks of mass 1, 1 against a clamped one).
  auto hertz_reference = [=](double m_eff) {
    return [=](Simulation& s) {
      const auto& P = s.world().particles;
      const double d = 2 * hr - std::hypot(P.x[1] - P.x[0], P.y[1] - P.y[0]);
      return std::sqrt(2 * estar * std::sqrt(rstar * d) / m_eff);
    };
  };
  const std::string hertz_what = "Hertz tangent 2 E* sqrt(R* delta) at the initial overlap";
  std::vector<StressScene> scenes;
  scenes.push_back(
      {"square_k_ratio_1e6", "square lattice 10x10, axis k = 1, diagonals k = 1e6, random displacement 1e-3",
       [&](const std::string& blk) {
         return "fracdem: 1\nseed: 3\n"
                "model: {type: square_lattice, nx: 10, ny: 10, spacing: 1.0, density: 1.0, diagonals: true}\n"
                "bonds: [{type: central_spring, family: axis, k: 1.0},\n"
                "        {type: central_spring, family: diagonal, k: 1.0e6}]\n" +
                blk + stop;
       },
       [](World& w) { random_displacement(w, 1e-3, 31); }, judge_energy, spring_reference, spring_what, true});
  scenes.push_back(
      {"honeycomb_k_ratio_1e6",
       "honeycomb 6x6, wall_length 1, vertical walls k = 1e6, inclined k = 1, random displacement 1e-4",
       [&](const std::string& blk) {
         return "fracdem: 1\nseed: 3\n"
                "model: {type: honeycomb_lattice, nx: 6, ny: 6, wall_length: 1.0, density: 1.0, wall_width: 0.1}\n"
                "bonds: [{type: central_spring, family: vertical, k: 1.0e6},\n"
                "        {type: central_spring, family: inclined, k: 1.0}]\n" +
                blk + stop;
       },
       [](World& w) { random_displacement(w, 1e-4, 37); }, judge_energy, spring_reference, spring_what, true});
  scenes.push_back({"triangular_mass_ratio_1e4",
                    "triangular lattice 10x10, k = 1, odd particles mass 1e-4, even 1, random displacement 1e-3",
                    [&](const std::string& blk) { return lattice(10, blk, stop); },
                    [](World& w) {
                      // No generator makes unequal masses on a lattice: set them here,
                      // with the inverse masses the integrators use (0 stays 0: prescribed).
                      auto& P = w.particles;
                      for (std::size_t p = 1; p < P.n; p += 2) {
                        P.mass[p] *= 1e-4;
                        if (P.inv_mass_x[p] != 0) P.inv_mass_x[p] = 1 / P.mass[p];
                        if (P.inv_mass_y[p] != 0) P.inv_mass_y[p] = 1 / P.mass[p];
                      }
                      random_displacement(w, 1e-3, 41);
                    },
                    judge_energy, spring_reference, spring_what, true});
  auto hertz_judge_moved = [hr](Simulation& s, double) -> std::string {
    const auto& P = s.world().particles;
    for (std::size_t p = 0; p < P.n; ++p)
      if (std::hypot(P.x[p] - P.x0[p], P.y[p] - P.y0[p]) > hr) return "a disk moved more than its radius";
    return "";
  };
  scenes.push_back(
      {"hertz_touch_rest", "two free Hertz disks touching at delta = 1e-12 r, at rest",
       [=](const std::string& blk) { return "fracdem: 1\n" + hertz_model + hertz_law + "}]\n" + blk + stop; },
       [](World&) {}, hertz_judge_moved, hertz_reference(0.5), hertz_what});
  scenes.push_back(
      {"hertz_touch_collision", "two free Hertz disks touching at delta = 1e-12 r, approaching at relative speed 0.01",
       [=](const std::string& blk) { return "fracdem: 1\n" + hertz_model + hertz_law + "}]\n" + blk + stop; },
       [](World& w) {
         w.particles.vx[0] = 0.005;
         w.particles.vx[1] = -0.005;
       },
       [](Simulation& s, double e0) -> std::string {
         // Elastic collision: the pair separates at the speed it came in.
         const auto& P = s.world().particles;
         const double e = s.kinetic_energy() + s.potential_energy();
         if (e > 1.5 * e0)
           return "energy after the collision " + fmt("%.3g", e / e0) + " x E0 (restitution " +
                  fmt("%.3g", std::fabs(P.vx[1] - P.vx[0]) / 0.01) + ")";
         return "";
       },
       hertz_reference(0.5), hertz_what});
  scenes.push_back({"hertz_touch_pressed",
                    "Hertz disk touching a clamped one at delta = 1e-12 r, pressed by gravity m g = 1, gamma_n = 20 "
                    "(equilibrium overlap " +
                        fmt("%.3g", delta_eq) + ", where the tangent omega is " +
                        fmt("%.4g", std::sqrt(2 * estar * std::sqrt(rstar * delta_eq))) + ")",
                    [=](const std::string& blk) {
                      return "fracdem: 1\n" + hertz_model + hertz_law + ", gamma_n: 20}]\n" +
                             "gravity: {g: [-1, 0]}\n" +
                             "loading: [{type: velocity, group: {x_below: 0.5}, v: [0, 0]}]\n" + blk + stop;
                    },
                    [](World&) {},
                    [=](Simulation& s, double) -> std::string {
                      const auto& P = s.world().particles;
                      const double d = 2 * hr - std::hypot(P.x[1] - P.x[0], P.y[1] - P.y[0]);
                      if (!(d > 0.5 * delta_eq && d < 1.5 * delta_eq))
                        return "final overlap " + fmt("%.3g", d) + " against the equilibrium " + fmt("%.3g", delta_eq);
                      return "";
                    },
                    hertz_reference(1.0), hertz_what});

  // Adaptive gear5 runs only where the plugin has a tolerance.
  bool adaptive = false;
  for (auto& I : integs)
    if (I.type == "gear5") {
      fracdem::Diagnostics diag;
      fracdem::load_scene_text(
          oscillator("integrator: {type: gear5, dt: 0.1, tolerance: 1e-9, dt_min: 1e-3, dt_max: 1}\n"), "probe", {},
          cat, diag);
      adaptive = diag.empty();
      if (!adaptive) std::printf("note: gear5 has no adaptive step (no tolerance parameter): adaptive runs skipped\n");
    }

  std::vector<StressRow> rows;
  std::vector<double> omega_refs, omega_kernels;
  for (auto& sc : scenes) {
    // ω_max of the initial state, from the kernel (it does not depend on Δt).
    double omega = 0, omega_ref = 0, e_probe = 0;
    {
      Built b = build_or_die(cat, sc.text("integrator: {type: velocity_verlet, dt: 1}\n"));
      sc.init(b.sim->world());
      b.sim->prepare();
      omega = b.sim->highest_mode().omega_max;
      omega_ref = sc.reference(*b.sim);
      e_probe = energy(*b.sim);
    }
    omega_refs.push_back(omega_ref);
    omega_kernels.push_back(omega);
    struct Run {
      Integ I;
      std::string mode;
      double factor;
    };
    std::vector<Run> runs;
    for (auto& I : integs) {
      if (I.type == "gear5" && I.c0 != 3.0 / 16.0) continue;  // the default c0 only
      runs.push_back({I, "fixed", 0.2});
      runs.push_back({I, "fixed", 1.5});
    }
    // The opt-in energy guard of the kernel (stop.max_kinetic_energy) on the
    // conservative scenes, at 2 E0: the kinetic energy of a stable run stays
    // below E0 (up to the scheme's energy error of a few per cent).
    if (sc.conservative)
      for (auto& I : integs)
        if (I.type != "gear5" || I.c0 == 3.0 / 16.0) runs.push_back({I, "fixed+ke_guard", 1.5});
    for (auto& I : integs)
      if (adaptive && I.type == "gear5" && I.c0 == 3.0 / 16.0) {
        runs.push_back({I, "adaptive", 0.2});
        runs.push_back({I, "adaptive", 1.5});
      }
    for (auto& rn : runs) {
      StressRow r;
      r.scene = sc.name;
      r.integrator = rn.I.label;
      r.mode = rn.mode;
      r.factor = rn.factor;
      r.omega = omega;
      r.omega_ref = omega_ref;
      r.limit = std::isfinite(rn.I.theory) && rn.I.theory > 0 ? rn.I.theory : 2.0;
      r.dt = omega > 0 ? rn.factor * r.limit / omega : 1.0;
      r.omega_dt = omega * r.dt;
      Integ I = rn.I;
      if (rn.mode == "adaptive") {
        // The first step at the factor × critical, free to shrink a thousandfold
        // and to grow to 1.5 × critical: the error control alone has to keep
        // the step stable.
        const double crit = omega > 0 ? r.limit / omega : 1.0;
        I.extra += ", tolerance: " + num(1e-9) + ", dt_min: " + num(r.dt * 1e-3) + ", dt_max: " + num(1.5 * crit);
      }
      std::string text = sc.text(integ_block(I, r.dt));
      if (rn.mode == "fixed+ke_guard")
        text.replace(
            text.find(stop), stop.size(),
            "stop: {max_steps: " + std::to_string(stress_steps) + ", max_kinetic_energy: " + num(2 * e_probe) + "}\n");
      if (verbose)
        std::fprintf(stderr, "stress: %s, %s, %s, %g x critical\n", r.scene.c_str(), r.integrator.c_str(),
                     r.mode.c_str(), r.factor);
      Built b = build_or_die(cat, text);
      Simulation& sim = *b.sim;
      sc.init(sim.world());
      sim.prepare();
      r.kernel_critical = sim.critical_dt();
      for (auto& w : sim.warnings()) r.warning += (r.warning.empty() ? "" : " | ") + w;
      const double e0 = energy(sim);
      fracdem::RunOptions opts;
      opts.quiet = true;
      const fracdem::RunResult res = sim.run(opts);
      r.steps = res.steps;
      r.final_dt = sim.world().dt;
      const bool finite = state_finite(sim.world()) && std::isfinite(energy(sim));
      if (e0 > 0) r.energy_ratio = energy(sim) / e0;
      if (res.status == fracdem::RunStatus::Failed) {
        r.outcome = "stopped";
        r.message = res.stop_reason;
        r.clear = r.message.find("step") != std::string::npos && r.message.find("particle") != std::string::npos;
      } else if (!finite) {
        r.outcome = "NaN_silently";
        r.message = "run " + res.stop_reason + " with a non-finite state";
      } else {
        r.judged = sc.judge(sim, e0);
        r.outcome = r.judged.empty() ? "stable" : "completed_wrong";
        r.message = res.stop_reason;
      }
      rows.push_back(r);
    }
  }
  auto q = [](const std::string& s) {
    std::string o = "\"";
    for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
    return o + "\"";
  };
  {
    std::ofstream f(out + "/stress.csv");
    f << "scene,integrator,mode,dt_factor,omega_max,omega_reference,limit,dt,omega_max_dt,kernel_critical_dt,warned,"
         "outcome,steps,"
         "final_dt,energy_end_over_E0,message_names_step_and_particle,judgement,message,warning\n";
    for (auto& r : rows)
      f << r.scene << "," << r.integrator << "," << r.mode << "," << num(r.factor) << "," << num(r.omega) << ","
        << num(r.omega_ref) << "," << num(r.limit) << "," << num(r.dt) << "," << num(r.omega_dt) << ","
        << num(r.kernel_critical) << "," << (r.warning.empty() ? "no" : "yes") << "," << r.outcome << "," << r.steps
        << "," << num(r.final_dt) << "," << num(r.energy_ratio) << ","
        << (r.outcome == "stopped" ? (r.clear ? "yes" : "no") : "") << "," << q(r.judged) << "," << q(r.message) << ","
        << q(r.warning) << "\n";
  }
  auto sc_conservative = [&](const std::string& name) {
    for (auto& sc : scenes)
      if (sc.name == name) return sc.conservative;
    return false;
  };
  std::printf("\n3. stress scenes (%ld steps each; dt = factor x limit / omega_max, omega_max from highest_mode())\n",
              stress_steps);
  for (std::size_t k = 0; k < scenes.size(); ++k)
    std::printf("   %-26s %s\n   %-26s omega_max: highest_mode() %.4g; %s: %.4g\n", scenes[k].name.c_str(),
                scenes[k].what.c_str(), "", omega_kernels[k], scenes[k].reference_what.c_str(), omega_refs[k]);
  std::printf("   %-26s %-16s %-14s %6s %11s %11s %6s %-16s %7s\n", "scene", "integrator", "mode", "factor",
              "omega_max", "dt", "warned", "outcome", "steps");
  for (auto& r : rows) {
    std::printf("   %-26s %-16s %-14s %6.2g %11.4g %11.4g %6s %-16s %7lld\n", r.scene.c_str(), r.integrator.c_str(),
                r.mode.c_str(), r.factor, r.omega, r.dt, r.warning.empty() ? "no" : "yes", r.outcome.c_str(),
                static_cast<long long>(r.steps));
    if (r.outcome == "stopped")
      std::printf("      %s%s\n", r.clear ? "" : "[message names no step/particle] ", r.message.c_str());
    if (!r.judged.empty()) std::printf("      %s\n", r.judged.c_str());
    if (r.mode == "adaptive") std::printf("      final dt %.4g\n", r.final_dt);
    if (r.outcome == "stable" && sc_conservative(r.scene)) std::printf("      E_end/E0 = %.4g\n", r.energy_ratio);
  }

  // ---- 3b. the guards' stride ----------------------------------------------
  // The kernel checks the state every 16 steps (and at step 0), not after the
  // last step: a run that ends between two checks is never looked at after
  // its blow-up. Reported, not part of --check (it is a gap of the kernel's
  // run loop, not of a scene): a 15-step run of the lattice of part 3 at 1.5
  // and at 1e12 times its critical step.
  struct Probe {
    double factor;
    std::string outcome, message, warning;
    double xmax = 0;
    std::int64_t steps = 0;
  };
  std::vector<Probe> probes;
  if (verlet) {
    for (double factor : {1.5, 1e12}) {
      Probe pr;
      pr.factor = factor;
      const double dt = factor * 2.0 / lat_omega_kernel;
      Built b = build_or_die(cat, lattice(kLatticeSide, integ_block(*verlet, dt), "stop: {max_steps: 15}\n"));
      Simulation& sim = *b.sim;
      random_displacement(sim.world(), 1e-3, 23);
      sim.prepare();
      for (auto& w : sim.warnings()) pr.warning += w;
      fracdem::RunOptions opts;
      opts.quiet = true;
      const fracdem::RunResult res = sim.run(opts);
      pr.steps = res.steps;
      const auto& P = sim.world().particles;
      for (std::size_t p = 0; p < P.n; ++p) {
        const double d = std::fabs(P.x[p] - P.x0[p]);
        if (!std::isfinite(d)) {
          pr.xmax = d;
          break;
        }
        pr.xmax = std::max(pr.xmax, d);
      }
      if (res.status == fracdem::RunStatus::Failed)
        pr.outcome = "stopped", pr.message = res.stop_reason;
      else if (!state_finite(sim.world()))
        pr.outcome = "NaN_silently", pr.message = "run " + res.stop_reason;
      else
        pr.outcome = "completed", pr.message = "run " + res.stop_reason;
      probes.push_back(pr);
    }
    std::ofstream f(out + "/guard_stride.csv");
    f << "scene,integrator,dt_factor,max_steps,outcome,steps,largest_displacement,warned,message\n";
    for (auto& pr : probes)
      f << "triangular_lattice_10x10,velocity_verlet," << num(pr.factor) << ",15," << pr.outcome << "," << pr.steps
        << "," << num(pr.xmax) << "," << (pr.warning.empty() ? "no" : "yes") << "," << q(pr.message) << "\n";
    std::printf(
        "\n3b. guard stride: the kernel checks every 16 steps; a 15-step run of the 10x10 lattice "
        "(velocity_verlet, random displacement 1e-3)\n");
    for (auto& pr : probes)
      std::printf(
          "   dt = %-6g x critical: %-13s after %lld steps, largest displacement %.3g, warned before the "
          "first step: %s%s\n",
          pr.factor, pr.outcome.c_str(), static_cast<long long>(pr.steps), pr.xmax, pr.warning.empty() ? "no" : "yes",
          pr.outcome == "stopped" ? "" : "  [kernel gap: reported as completed, no guard ran after step 0]");
  }

  // ---- checks -------------------------------------------------------------
  std::vector<std::string> failures;
  auto find = [&](const std::string& sys, const std::string& integ) -> const LimitRow* {
    for (auto& r : limits)
      if (r.system == sys && r.integrator == integ) return &r;
    return nullptr;
  };
  if (!verlet) failures.push_back("velocity_verlet is not in the catalog");
  if (auto* r = find("oscillator", "velocity_verlet"); r && std::fabs(r->measured / 2.0 - 1) > 0.01)
    failures.push_back("velocity_verlet limit on the oscillator " + fmt("%.4g", r->measured) +
                       " is not within 1 % of 2");
  if (auto* r = find("oscillator", "gear5(c0=3/16)")) {
    if (std::fabs(r->measured / 0.313 - 1) > 0.05)
      failures.push_back("gear5 (c0 = 3/16) limit on the oscillator " + fmt("%.4g", r->measured) +
                         " is not within 5 % of 0.313");
  } else if (check) {
    failures.push_back("gear5 is not in the catalog");
  }
  for (auto& r : rows)
    if (r.outcome == "NaN_silently")
      failures.push_back("stress scene " + r.scene + " with " + r.integrator + " at " + fmt("%.2g", r.factor) +
                         " x critical ended with a non-finite state and no guard message");
  std::printf("\n");
  for (auto& f : failures) std::printf("FAILED: %s\n", f.c_str());
  if (failures.empty())
    std::printf(
        "checks passed: Verlet limit within 1 %% of 2, Gear5 (3/16) within 5 %% of 0.313, "
        "no stress scene ended in silent NaN\n");
  return check && !failures.empty() ? 1 : 0;
}
