// Run time against error (issue 5, docs/accuracy.md "Work–precision"): for each
// integrator and a range of time steps (tolerances for adaptive Gear) it runs a
// reference case, measures the wall time of the steps and the error, and writes
// work_precision.csv; scripts/plot-work-precision draws error against run time
// (log–log, one line per integrator) from it.
//
// Cases:
//  beam_vibration      a free 24 × 6 Timoshenko-beam lattice set vibrating by an
//                      initial velocity of its right columns, undamped (smooth);
//                      error: RMS difference of all coordinates (x, y, r θ) at the
//                      end from a reference run (gear5 at a step 8× below the
//                      smallest of the sweep, Hermite-interpolated to the run's
//                      own end time), over the RMS displacement of the reference.
//  hertz_collision     two disks meeting head-on, undamped (non-smooth force at
//                      δ = 0); errors against the analytic Hertz values: the
//                      restitution (1), the contact duration t_c = 2.94328 δ_max/v0
//                      and the largest overlap δ_max = (5 m_eff v0²/(4K))^(2/5);
//                      entry and exit are located by linear interpolation of the
//                      overlap between steps; error = the largest relative one.
//  lattice_first_break a 20 × 10 triangular spring lattice pulled at a constant
//                      rate with light damping until its first bond reaches its
//                      strain threshold; errors: the applied strain at that moment
//                      (located by interpolating the largest bond strain between
//                      steps) and the stress–strain curve up to it (largest stress
//                      difference at 50 strains, over the stress at the break),
//                      against a reference run as above; error = the larger.
// Integrators: velocity_verlet, leapfrog and gear5 (fixed step) at steps from
// about 0.3 of the critical one downwards, halving; gear5 with `tolerance` (if
// the plugin has it) over tolerances, starting at 1/100 of the smallest fixed
// step and limited to the largest. A run
// the kernel stops (time-step guard) is recorded with status "unstable".
//
// Usage: bench_accuracy [--out DIR] [--quick] [--check] [--case NAME]
//   --quick: fewer steps per sweep; --check: exit 1 unless velocity Verlet and
//   leapfrog converge with order 2 ± 0.2 on the smooth case (the ctest runs both).
// Also written: orders.csv, the observed order log2(e(Δt)/e(Δt/2)) of each
// fixed-step integrator between its two smallest steps.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "scene.hpp"
#include "simulation.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

struct Method {
  std::string label;       // line in the plot
  std::string integrator;  // plugin
  double dt = 0;
  double tolerance = 0;    // adaptive gear only
  double dt_max = 0;       // adaptive gear only
  std::string block() const {
    std::string s = "integrator: {type: " + integrator + ", dt: " + num(dt);
    // Adaptive: dt is the first step, taken before any error estimate exists
    // and with the higher derivatives of the start set to zero (an error of
    // order Δt³ that later steps never remove), so it is 1/100 of the sweep's
    // smallest step and the controller grows it; dt_max is the largest stable
    // fixed step.
    if (tolerance > 0)
      s += ", tolerance: " + num(tolerance) + ", dt_min: " + num(1e-6 * dt) + ", dt_max: " + num(dt_max);
    return s + "}\n";
  }
};

struct Row {
  std::string case_name, label;
  double dt = 0, tolerance = 0;
  long steps = 0;
  double wall = 0, error = 0;
  std::string status = "ok";
  std::string detail;  // case-specific errors, "name=value;…"
};

struct Built {
  std::unique_ptr<fracdem::Scene> scene;
  std::unique_ptr<fracdem::Simulation> sim;
};

fracdem::PluginCatalog& catalog() {
  static fracdem::PluginCatalog c;
  return c;
}

Built build(const std::string& text) {
  Built b;
  fracdem::Diagnostics diag;
  b.scene = std::make_unique<fracdem::Scene>(fracdem::load_scene_text(text, "bench_accuracy", {}, catalog(), diag));
  if (!diag.empty()) throw std::runtime_error(diag.format() + "\n" + text);
  b.sim = std::make_unique<fracdem::Simulation>(*b.scene, catalog());
  return b;
}

bool has_integrator(const std::string& name) {
  const auto names = catalog().available("integrator");
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool gear_is_adaptive() {
  return has_integrator("gear5") && catalog().get("integrator", "gear5").schema.find("tolerance") != nullptr;
}

// A trajectory sampled every `every` steps: positions and velocities of every
// coordinate, for cubic Hermite interpolation at any time.
struct Trajectory {
  std::vector<double> t;
  std::vector<std::vector<double>> q, v;
  void record(const fracdem::World& w) {
    const auto& P = w.particles;
    std::vector<double> qq, vv;
    for (std::size_t p = 0; p < P.n; ++p) {
      qq.push_back(P.x[p]), qq.push_back(P.y[p]);
      vv.push_back(P.vx[p]), vv.push_back(P.vy[p]);
      if (P.has_rotations) qq.push_back(P.theta[p]), vv.push_back(P.omega[p]);
    }
    t.push_back(w.time);
    q.push_back(std::move(qq));
    v.push_back(std::move(vv));
  }
  std::vector<double> at(double time) const {
    std::size_t k = std::upper_bound(t.begin(), t.end(), time) - t.begin();
    k = std::clamp<std::size_t>(k, 1, t.size() - 1);
    const double h = t[k] - t[k - 1], s = (time - t[k - 1]) / h;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    std::vector<double> out(q[k].size());
    for (std::size_t c = 0; c < out.size(); ++c)
      out[c] = h00 * q[k - 1][c] + h10 * h * v[k - 1][c] + h01 * q[k][c] + h11 * h * v[k][c];
    return out;
  }
};

// Runs until the clock reaches t_end (within half a step); returns the wall
// time of the steps alone. A guard that stops the run throws.
template <class F>
double run_until(fracdem::Simulation& sim, double t_end, F&& after_step) {
  sim.prepare();
  const auto t0 = Clock::now();
  auto& w = sim.world();
  while (w.time < t_end - 0.5 * w.dt) {
    sim.step();
    after_step(w);
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- beam_vibration ---------------------------------------------------------------

std::string beam_scene(const Method& m) {
  return "fracdem: 1\nseed: 1\n"
         "model: {type: square_lattice, nx: 24, ny: 6, spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.2}]\n" +
         m.block() +
         "loading: [{type: initial_velocity, group: {x_above: 20.5}, v: [0.002, 0.01]}]\n"
         "stop: {max_steps: 1000000000}\n";
}
constexpr double kBeamEnd = 60.0;  // about three periods of the slowest bending mode

// RMS over coordinates of a − b, rotations scaled by the spacing (1).
double rms_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t c = 0; c < a.size(); ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

// ---- hertz_collision --------------------------------------------------------------

constexpr double kE = 1.0e4, kNu = 0.3, kR = 0.5, kV = 0.1;
std::string hertz_scene(const Method& m) {
  return "fracdem: 1\n"
         "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: " + num(1.0 + 2 * kV * 0.01) + ", radius: " +
         num(kR) + ", density: " + num(1.0 / (M_PI * kR * kR)) + "}\n"
         "contacts: [{type: hertz_disk, E: " + num(kE) + ", nu: " + num(kNu) + "}]\n" + m.block() +
         "loading:\n"
         "  - {type: initial_velocity, group: {x_below: 0.1}, v: [" + num(kV) + ", 0]}\n"
         "  - {type: initial_velocity, group: {x_above: 0.9}, v: [" + num(-kV) + ", 0]}\n"
         "stop: {max_steps: 1000000000}\n";
}
struct HertzExact {
  double dmax, tc;
};
HertzExact hertz_exact() {
  const double estar = kE / (2 * (1 - kNu * kNu)), K = 4.0 / 3.0 * estar * std::sqrt(kR / 2);
  const double v0 = 2 * kV, meff = 0.5;
  const double dmax = std::pow(5 * meff * v0 * v0 / (4 * K), 0.4);
  // ∫₀¹ dx / √(1 − x^(5/2)) = √π Γ(7/5) / Γ(9/10) = 1.4716376
  return {dmax, 2 * std::sqrt(M_PI) * std::tgamma(1.4) / std::tgamma(0.9) * dmax / v0};
}

// ---- lattice_first_break ----------------------------------------------------------

constexpr double kEpsMax = 0.01, kRate = 2e-5;
std::string lattice_scene(const Method& m) {
  return "fracdem: 1\nseed: 3\n"
         "model: {type: triangular_lattice, nx: 20, ny: 10, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n"
         "fracture: [{type: strain_rotation, eps_max: " + num(kEpsMax) + "}]\n" + m.block() +
         "loading:\n"
         "  - {type: velocity, group: {x_below: 0.5}, v: [" + num(-0.5 * kRate * 19) + ", 0], dofs: x}\n"
         "  - {type: velocity, group: {x_above: 18.5}, v: [" + num(0.5 * kRate * 19) + ", 0], dofs: x}\n"
         "damping: {type: viscous, gamma: 0.05}\n"
         "stop: {max_steps: 1000000000}\n";
}

struct Curve {
  std::vector<double> strain, stress;
  double break_strain = 0;
};

Curve pull_to_first_break(fracdem::Simulation& sim, double& wall, long& steps) {
  Curve c;
  sim.prepare();
  auto& w = sim.world();
  double prev_max = 0, prev_strain = 0;
  const auto t0 = Clock::now();
  for (;;) {
    sim.step();
    const auto obs = sim.observe();
    double mx = 0;
    for (const auto& t : w.bonds)
      for (double e : t.strain) mx = std::max(mx, e);
    const double eps = obs.get("strain");
    c.strain.push_back(eps);
    c.stress.push_back(obs.get("stress"));
    if (mx >= kEpsMax || w.broken_count() > 0) {
      // The moment the largest bond strain crossed the threshold, by linear interpolation.
      const double s = mx > prev_max ? (kEpsMax - prev_max) / (mx - prev_max) : 1.0;
      c.break_strain = prev_strain + std::clamp(s, 0.0, 1.0) * (eps - prev_strain);
      break;
    }
    prev_max = mx, prev_strain = eps;
    if (w.time > 1e7) throw std::runtime_error("no break");
  }
  wall = std::chrono::duration<double>(Clock::now() - t0).count();
  steps = static_cast<long>(w.step);
  return c;
}

double interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  std::size_t k = std::upper_bound(x.begin(), x.end(), at) - x.begin();
  k = std::clamp<std::size_t>(k, 1, x.size() - 1);
  const double s = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + s * (y[k] - y[k - 1]);
}

// ---- sweeps -----------------------------------------------------------------------

std::vector<Method> methods(double dt_max, int halvings, const std::vector<double>& tolerances) {
  std::vector<Method> out;
  for (const char* name : {"velocity_verlet", "leapfrog", "gear5"}) {
    if (!has_integrator(name)) continue;
    for (int k = 0; k < halvings; ++k) out.push_back({name, name, dt_max / std::pow(2.0, k), 0});
  }
  if (gear_is_adaptive())
    for (double tol : tolerances)
      out.push_back({"gear5 adaptive", "gear5", dt_max / std::pow(2.0, halvings - 1) / 100, tol, dt_max});
  return out;
}

// Runs `one` for every method; a run shorter than 50 ms is repeated (up to
// 1000 times) and its wall time averaged, so short runs are timed above the
// clock's noise.
template <class F>
void sweep(const std::string& name, const std::vector<Method>& ms, std::vector<Row>& rows, F&& one) {
  for (const auto& m : ms) {
    Row r;
    r.case_name = name, r.label = m.label, r.dt = m.dt, r.tolerance = m.tolerance;
    try {
      one(m, r);
      double total = r.wall;
      int reps = 1;
      while (total < 0.05 && reps < 1000) {
        Row again = r;
        one(m, again);
        total += again.wall;
        ++reps;
      }
      r.wall = total / reps;
    } catch (const std::exception& e) {
      r.status = "unstable";
      r.detail = e.what();
      r.detail = r.detail.substr(0, r.detail.find('\n'));
      std::replace(r.detail.begin(), r.detail.end(), ',', ';');
      std::replace(r.detail.begin(), r.detail.end(), '\n', ' ');
    }
    std::printf("%-20s %-16s dt %-10.4g tol %-8.2g steps %-8ld wall %-9.4g error %-10.4g %s\n", name.c_str(),
                r.label.c_str(), r.dt, r.tolerance, r.steps, r.wall, r.error, r.status.c_str());
    std::fflush(stdout);
    rows.push_back(r);
  }
}

void beam_vibration(bool quick, std::vector<Row>& rows) {
  // The critical step of this lattice, to scale the sweep.
  auto probe = build(beam_scene({"", "velocity_verlet", 0.01, 0}));
  probe.sim->prepare();
  const double wmax = probe.sim->highest_mode().omega_max;
  const double dt0 = 0.3 / wmax;  // inside gear5's limit ω Δt < 0.31
  const int halvings = quick ? 3 : 7;
  // Reference: gear5 at 8× below the smallest step of the sweep.
  const double dt_ref = dt0 / std::pow(2.0, halvings - 1) / 8;
  auto ref = build(beam_scene({"", "gear5", dt_ref, 0}));
  Trajectory tr;
  const auto& P0 = ref.sim->world().particles;
  ref.sim->prepare();
  tr.record(ref.sim->world());
  long k = 0;
  run_until(*ref.sim, kBeamEnd + 10 * dt0, [&](const fracdem::World& w) {
    if (++k % 4 == 0) tr.record(w);
  });
  std::vector<double> rest;
  for (std::size_t p = 0; p < P0.n; ++p) {
    rest.push_back(P0.x0[p]), rest.push_back(P0.y0[p]);
    if (P0.has_rotations) rest.push_back(P0.theta0[p]);
  }
  const double scale = rms_diff(tr.at(kBeamEnd), rest);
  std::printf("beam_vibration: omega_max %.4g, reference gear5 dt %.3g, RMS displacement at t = %g: %.4g\n", wmax,
              dt_ref, kBeamEnd, scale);
  sweep("beam_vibration", methods(dt0, halvings, {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}), rows,
        [&](const Method& m, Row& r) {
          auto b = build(beam_scene(m));
          r.wall = run_until(*b.sim, kBeamEnd, [](const fracdem::World&) {});
          Trajectory end;
          end.record(b.sim->world());
          r.steps = static_cast<long>(b.sim->world().step);
          r.error = rms_diff(end.q[0], tr.at(b.sim->world().time)) / scale;
          if (!std::isfinite(r.error)) throw std::runtime_error("non-finite error");
        });
}

void hertz_collision(bool quick, std::vector<Row>& rows) {
  const HertzExact ex = hertz_exact();
  const int halvings = quick ? 3 : 9;
  sweep("hertz_collision", methods(ex.tc / 20, halvings, {1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12}), rows,
        [&](const Method& m, Row& r) {
          auto b = build(hertz_scene(m));
          auto& sim = *b.sim;
          sim.prepare();
          auto& w = sim.world();
          const auto& P = w.particles;
          double prev_d = 2 * kR - (P.x[1] - P.x[0]), prev_t = w.time, t_in = -1, t_out = -1, dmax = 0;
          const auto t0 = Clock::now();
          while (t_out < 0) {
            sim.step();
            const double d = 2 * kR - (P.x[1] - P.x[0]);
            dmax = std::max(dmax, d);
            if (d > 0 && prev_d <= 0) t_in = prev_t + (w.time - prev_t) * (-prev_d) / (d - prev_d);
            if (d <= 0 && prev_d > 0 && t_in >= 0) t_out = prev_t + (w.time - prev_t) * prev_d / (prev_d - d);
            prev_d = d, prev_t = w.time;
            if (w.time > 100 * ex.tc) throw std::runtime_error("the disks never separated");
          }
          r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
          r.steps = static_cast<long>(w.step);
          // After separation the velocities are constant: the restitution.
          const double e = (P.vx[1] - P.vx[0]) / (2 * kV);
          const double e_rest = std::fabs(e - 1), e_tc = std::fabs(t_out - t_in - ex.tc) / ex.tc,
                       e_dmax = std::fabs(dmax - ex.dmax) / ex.dmax;
          // δ_max from the samples is resolved to O(Δt²) only at the sampled steps.
          r.error = std::max(e_rest, e_tc);
          r.detail = "restitution=" + num(e) + ";duration_error=" + num(e_tc) + ";max_overlap_error=" + num(e_dmax);
        });
}

void lattice_first_break(bool quick, std::vector<Row>& rows) {
  auto probe = build(lattice_scene({"", "velocity_verlet", 0.01, 0}));
  probe.sim->prepare();
  const double wmax = probe.sim->highest_mode().omega_max;
  const double dt0 = 0.3 / wmax;
  const int halvings = quick ? 2 : 6;
  const double dt_ref = dt0 / std::pow(2.0, halvings - 1) / 8;
  auto ref = build(lattice_scene({"", "gear5", dt_ref, 0}));
  double wall_ref;
  long steps_ref;
  const Curve cref = pull_to_first_break(*ref.sim, wall_ref, steps_ref);
  std::printf("lattice_first_break: omega_max %.4g, reference gear5 dt %.3g: first break at strain %.8g\n", wmax,
              dt_ref, cref.break_strain);
  const double sigma_b = interp(cref.strain, cref.stress, cref.break_strain);
  sweep("lattice_first_break", methods(dt0, halvings, {1e-5, 1e-6, 1e-7, 1e-8, 1e-9}), rows,
        [&](const Method& m, Row& r) {
          auto b = build(lattice_scene(m));
          const Curve c = pull_to_first_break(*b.sim, r.wall, r.steps);
          const double e_break = std::fabs(c.break_strain - cref.break_strain) / cref.break_strain;
          double e_curve = 0;
          const double top = std::min(c.break_strain, cref.break_strain);
          for (int k = 1; k <= 50; ++k) {
            const double eps = top * k / 50.0;
            e_curve = std::max(e_curve, std::fabs(interp(c.strain, c.stress, eps) - interp(cref.strain, cref.stress, eps)));
          }
          e_curve /= std::fabs(sigma_b);
          r.error = std::max(e_break, e_curve);
          r.detail = "break_strain=" + num(c.break_strain) + ";break_strain_error=" + num(e_break) +
                     ";curve_error=" + num(e_curve);
        });
}

// Wall time a method needs to reach an error, by log–log interpolation along
// its sweep (points ordered by run time, errors made monotone); inf if never.
double time_to_reach(std::vector<Row> pts, double target) {
  std::sort(pts.begin(), pts.end(), [](const Row& a, const Row& b) { return a.wall < b.wall; });
  double best = HUGE_VAL;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (pts[k].error <= target) {
      if (k == 0 || pts[k - 1].error <= target) return std::min(best, pts[k].wall);
      const double l0 = std::log(pts[k - 1].error), l1 = std::log(pts[k].error);
      const double s = (std::log(target) - l0) / (l1 - l0);
      return std::exp(std::log(pts[k - 1].wall) + s * (std::log(pts[k].wall) - std::log(pts[k - 1].wall)));
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "bench_results/accuracy", only;
  bool quick = false, check = false;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--out") && k + 1 < argc) out = argv[++k];
    else if (!std::strcmp(argv[k], "--check")) check = true;
    else if (!std::strcmp(argv[k], "--case") && k + 1 < argc) only = argv[++k];
    else if (!std::strcmp(argv[k], "--quick")) quick = true;
    else {
      std::fprintf(stderr, "usage: bench_accuracy [--out DIR] [--quick] [--check] [--case beam_vibration|hertz_collision|lattice_first_break]\n");
      return 2;
    }
  }
  std::vector<Row> rows;
  try {
    if (only.empty() || only == "beam_vibration") beam_vibration(quick, rows);
    if (only.empty() || only == "hertz_collision") hertz_collision(quick, rows);
    if (only.empty() || only == "lattice_first_break") lattice_first_break(quick, rows);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_accuracy: %s\n", e.what());
    return 1;
  }
  fs::create_directories(out);
  {
    std::ofstream f(fs::path(out) / "work_precision.csv");
    f << "case,integrator,dt,tolerance,steps,wall_s,error,status,detail\n";
    for (const auto& r : rows)
      f << r.case_name << "," << r.label << "," << num(r.dt) << "," << num(r.tolerance) << "," << r.steps << ","
        << num(r.wall) << "," << num(r.error) << "," << r.status << "," << r.detail << "\n";
  }
  // Which integrator needs the least run time for a given error.
  std::ofstream f(fs::path(out) / "winners.csv");
  f << "case,target_error,winner,wall_s\n";
  std::vector<std::string> cases, labels;
  for (const auto& r : rows) {
    if (std::find(cases.begin(), cases.end(), r.case_name) == cases.end()) cases.push_back(r.case_name);
    if (std::find(labels.begin(), labels.end(), r.label) == labels.end()) labels.push_back(r.label);
  }
  std::printf("\nleast run time to reach an error:\n");
  for (const auto& c : cases)
    for (double target : {1e-3, 1e-6, 1e-9}) {
      std::string winner = "none";
      double best = HUGE_VAL;
      for (const auto& l : labels) {
        std::vector<Row> pts;
        for (const auto& r : rows)
          if (r.case_name == c && r.label == l && r.status == "ok") pts.push_back(r);
        const double t = time_to_reach(pts, target);
        if (t < best) best = t, winner = l;
      }
      std::printf("  %-20s error %-6.0e %-16s %s\n", c.c_str(), target, winner.c_str(),
                  std::isfinite(best) ? (num(best) + " s").c_str() : "(no integrator reached it)");
      f << c << "," << num(target) << "," << winner << "," << (std::isfinite(best) ? num(best) : "") << "\n";
    }
  // Observed orders of the fixed-step integrators between their two smallest steps.
  std::ofstream fo(fs::path(out) / "orders.csv");
  fo << "case,integrator,dt,order\n";
  bool ok = true;
  std::printf("\nobserved order log2(e(dt)/e(dt/2)) at the two smallest steps:\n");
  for (const auto& c : cases)
    for (const auto& l : labels) {
      std::vector<Row> pts;
      for (const auto& r : rows)
        if (r.case_name == c && r.label == l && r.status == "ok" && r.tolerance == 0) pts.push_back(r);
      if (pts.size() < 2) continue;
      std::sort(pts.begin(), pts.end(), [](const Row& a, const Row& b) { return a.dt > b.dt; });
      const Row &a = pts[pts.size() - 2], &b = pts.back();
      const double order = std::log2(a.error / b.error);
      std::printf("  %-20s %-16s dt %-10.4g order %.3f\n", c.c_str(), l.c_str(), b.dt, order);
      fo << c << "," << l << "," << num(b.dt) << "," << num(order) << "\n";
      if (check && c == "beam_vibration" && (l == "velocity_verlet" || l == "leapfrog") && std::fabs(order - 2) > 0.2) {
        std::fprintf(stderr, "bench_accuracy: %s on %s converges with order %.3f, not 2 ± 0.2\n", l.c_str(), c.c_str(), order);
        ok = false;
      }
    }
  std::printf("wrote %s/work_precision.csv, winners.csv and orders.csv\n", out.c_str());
  return ok ? 0 : 1;
}
