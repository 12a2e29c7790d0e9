// Gear fifth-order predictor-corrector for second-order equations (Wittel et al. Eq. 8,
// docs/physics.md "Gear predictor–corrector, fifth order"), six values per
// coordinate: r_k = Δt^k/k! d^k x/dt^k. r0 and r1 live in the state as x and v
// (r1 = v Δt); r2..r5 are kept here.
// Predict with the Pascal triangle, correct with Δ = a Δt²/2 - r2^p:
//   r_k += c_k Δ,  c = (c0, 251/360, 1, 11/18, 1/6, 1/60), c0 = 3/16 by default
// (3/20 for forces that depend on positions only, Allen & Tildesley).
//
// Adaptive step (docs/physics.md "Adaptive step", seed: "sum of the correction
// terms"), only with `tolerance`: the local error estimate of a step is the
// largest correction the corrector applies to a free coordinate, e = max c0 |Δ|
// (a rotation counts as radius × c0 |Δθ|, the arc its surface point is moved).
// On smooth motion Δ ∝ Δt⁶, so the next step is
//   Δt' = Δt · clamp(safety (tolerance / e)^(1/6), shrink, grow),
// kept within [dt_min, dt_max]. A step whose estimate exceeds the tolerance is
// rejected (`reject: true`, the default): the history r2..r5 goes back to the
// start of the step, the kernel restores the particles and contacts and the
// step is redone with the shrunk Δt (before any fracture check). With
// `reject: false` it is accepted and only the next step shrinks. When the step
// is already dt_min and e still exceeds the tolerance, the run stops with an
// error naming the coordinate. On a change
// of Δt every stored r_k is rescaled by (Δt'/Δt)^k before the next predict
// (r1 = v Δt is held as v and needs nothing). Without `tolerance` nothing of
// this runs and the fixed-step arithmetic is the one it always was.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"
#include "fracdem/parallel.hpp"

namespace {

// Largest entry of e[0..m), a non-finite entry counting as +inf. A max is
// exact, so the result is the same for any thread count and split.
double largest(const double* e, long m) {
  double r = 0;
  if (m > fracdem::parallel_grain()) {
#pragma omp parallel for schedule(static) reduction(max : r)
    for (long k = 0; k < m; ++k) r = std::max(r, std::isfinite(e[k]) ? e[k] : HUGE_VAL);
  } else {
    for (long k = 0; k < m; ++k) r = std::max(r, std::isfinite(e[k]) ? e[k] : HUGE_VAL);
  }
  return r;
}

class Gear5 final : public fracdem::Integrator {
 public:
  explicit Gear5(const fracdem::Params& p)
      : dt_(p.number("dt")),
        c0_(p.number("c0")),
        adaptive_(p.has("tolerance")),
        tol_(adaptive_ ? p.number("tolerance") : 0.0),
        dt_min_(p.has("dt_min") ? p.number("dt_min") : 0.0),
        dt_max_(p.has("dt_max") ? p.number("dt_max") : 0.0),
        grow_(p.number("grow")),
        shrink_(p.number("shrink")),
        safety_(p.number("safety")),
        reject_(p.boolean("reject")) {
    if (adaptive_ && !(dt_min_ <= dt_ && dt_ <= dt_max_)) {
      std::ostringstream os;
      os << p.where() << ".dt: the first step " << dt_ << " must lie between dt_min = " << dt_min_
         << " and dt_max = " << dt_max_;
      throw std::invalid_argument(os.str());
    }
  }
  static void describe(fracdem::Schema& s) {
    s.number("dt").unit("s").positive().required().doc("time step Δt (with tolerance: the first step)");
    s.number("c0").unit("1").fallback(3.0 / 16.0).min(0).max(1).doc(
        "corrector coefficient c0: 3/16 with velocity-dependent forces (damping), 3/20 for position-only forces");
    s.number("tolerance").unit("m").positive().doc(
        "adaptive step: largest local error estimate c0 |Δ| allowed per step on a free coordinate (a rotation "
        "counts as radius × angle); absent: fixed step");
    s.number("dt_min").unit("s").positive().doc(
        "with tolerance: smallest step; the run stops when the tolerance would need a smaller one");
    s.number("dt_max").unit("s").positive().doc("with tolerance: largest step");
    s.number("grow").unit("1").fallback(1.2).min(1).max(10).doc(
        "with tolerance: largest factor by which one step may exceed the one before");
    s.number("shrink").unit("1").fallback(0.5).min(0, true).max(1).doc(
        "with tolerance: smallest factor by which one step may fall below the one before");
    s.number("safety").unit("1").fallback(0.875).min(0, true).max(1).doc(
        "with tolerance: the step aims at safety^6 × tolerance, so that the next error stays within it");
    s.boolean("reject").fallback(true).doc(
        "with tolerance: redo a step whose error estimate exceeds the tolerance with the smaller step (false: accept "
        "it and shrink the next)");
    s.together("tolerance", {"dt_min", "dt_max"});
    s.together("dt_min", {"tolerance"});
    s.together("dt_max", {"tolerance"});
  }
  double initial_dt() const override { return dt_; }
  bool integrates_rotations() const override { return true; }
  // Largest ω Δt at which one step on x'' = −ω² x does not amplify
  // (|λ| ≤ 1 + 1e-9 for every eigenvalue of the amplification matrix): 0.313
  // for c0 = 3/16; c0 = 3/20 grows slightly at any step (|λ| − 1 = 7e-10 at
  // ω Δt = 0.1), so its practical limit is where that growth passes 1e-9.
  double stability_limit() const override { return limit_; }
  double max_dt() const override { return adaptive_ ? dt_max_ : dt_; }
  bool rejects_steps() const override { return adaptive_ && reject_; }
  // After correct(): a step over the tolerance goes back (r2..r5 and the step
  // they are scaled with, as before predict); the kernel redoes it with
  // next_dt(), which shrinks by the same rule. At dt_min nothing can shrink:
  // accept, and next_dt() stops the run.
  bool accept(fracdem::World& w) override {
    const double e = largest(err_.data(), static_cast<long>(err_.size()));
    if (!(e > tol_) || w.dt <= dt_min_) return true;
    for (int k = 0; k < 4; ++k) r_[k].swap(saved_r_[k]);
    h_ = saved_h_;
    return false;
  }

  void init(fracdem::World& w) override {
    auto& P = w.particles;
    ncoord_ = P.has_rotations ? 3 : 2;
    for (auto& r : r_) r.assign(ncoord_ * P.n, 0.0);
    if (adaptive_) err_.assign(ncoord_ * P.n, 0.0);
    h_ = w.dt;
    // Start from rest in the higher derivatives: r2 from the initial forces.
    const double h2 = 0.5 * w.dt * w.dt;
    for (std::size_t p = 0; p < P.n; ++p) {
      r_[0][p] = h2 * P.fx[p] * P.inv_mass_x[p];
      r_[0][P.n + p] = h2 * P.fy[p] * P.inv_mass_y[p];
      if (ncoord_ == 3) r_[0][2 * P.n + p] = h2 * P.torque[p] * P.inv_inertia[p];
    }
  }

  void predict(fracdem::World& w) override {
    auto& P = w.particles;
    const long n = static_cast<long>(P.n);
    if (adaptive_ && reject_) {  // the history at the start of the step, for accept()
      for (int k = 0; k < 4; ++k) saved_r_[k] = r_[k];
      saved_h_ = h_;
    }
    if (w.dt != h_) rescale(w.dt / h_, ncoord_ * n);
    h_ = w.dt;
    const double h = w.dt, ih = 1.0 / w.dt;
    double* pos[3] = {P.x.data(), P.y.data(), P.has_rotations ? P.theta.data() : nullptr};
    double* vel[3] = {P.vx.data(), P.vy.data(), P.has_rotations ? P.omega.data() : nullptr};
    for (int c = 0; c < ncoord_; ++c) {
      double* x = pos[c];
      double* v = vel[c];
      double* r2 = r_[0].data() + c * n;
      double* r3 = r_[1].data() + c * n;
      double* r4 = r_[2].data() + c * n;
      double* r5 = r_[3].data() + c * n;
      fracdem::parallel_for(n, [=](long p) {
        const double r1 = v[p] * h;
        x[p] += r1 + r2[p] + r3[p] + r4[p] + r5[p];
        v[p] = (r1 + 2 * r2[p] + 3 * r3[p] + 4 * r4[p] + 5 * r5[p]) * ih;
        r2[p] += 3 * r3[p] + 6 * r4[p] + 10 * r5[p];
        r3[p] += 4 * r4[p] + 10 * r5[p];
        r4[p] += 5 * r5[p];
      });
    }
  }

  void correct(fracdem::World& w) override {
    auto& P = w.particles;
    const long n = static_cast<long>(P.n);
    const double h2 = 0.5 * w.dt * w.dt, ih = 1.0 / w.dt;
    const double c0 = c0_, c1 = 251.0 / 360.0, c3 = 11.0 / 18.0, c4 = 1.0 / 6.0, c5 = 1.0 / 60.0;
    double* pos[3] = {P.x.data(), P.y.data(), P.has_rotations ? P.theta.data() : nullptr};
    double* vel[3] = {P.vx.data(), P.vy.data(), P.has_rotations ? P.omega.data() : nullptr};
    const double* frc[3] = {P.fx.data(), P.fy.data(), P.has_rotations ? P.torque.data() : nullptr};
    const double* inv[3] = {P.inv_mass_x.data(), P.inv_mass_y.data(),
                            P.has_rotations ? P.inv_inertia.data() : nullptr};
    for (int c = 0; c < ncoord_; ++c) {
      double* x = pos[c];
      double* v = vel[c];
      const double* f = frc[c];
      const double* im = inv[c];
      double* r2 = r_[0].data() + c * n;
      double* r3 = r_[1].data() + c * n;
      double* r4 = r_[2].data() + c * n;
      double* r5 = r_[3].data() + c * n;
      if (!adaptive_) {
        fracdem::parallel_for(n, [=](long p) {
          const double d = h2 * f[p] * im[p] - r2[p];
          x[p] += c0 * d;
          v[p] += c1 * d * ih;
          r2[p] += d;
          r3[p] += c3 * d;
          r4[p] += c4 * d;
          r5[p] += c5 * d;
        });
        continue;
      }
      // The same correction, and the estimate of each free coordinate: the
      // distance c0 |Δ| it moves x (for θ, times the radius: a length too).
      double* e = err_.data() + c * n;
      const double* len = c == 2 ? P.radius.data() : nullptr;
      fracdem::parallel_for(n, [=](long p) {
        const double d = h2 * f[p] * im[p] - r2[p];
        x[p] += c0 * d;
        v[p] += c1 * d * ih;
        r2[p] += d;
        r3[p] += c3 * d;
        r4[p] += c4 * d;
        r5[p] += c5 * d;
        e[p] = im[p] != 0.0 ? c0 * std::fabs(d) * (len ? len[p] : 1.0) : 0.0;
      });
    }
  }

  double next_dt(const fracdem::World& w) override {
    if (!adaptive_) return w.dt;
    const double e = largest(err_.data(), static_cast<long>(err_.size()));
    const double h = w.dt;
    if (!(e < HUGE_VAL)) fail(w, e, "is not finite: the motion blew up");
    const double f = e > 0 ? std::clamp(safety_ * std::pow(tol_ / e, 1.0 / 6.0), shrink_, grow_) : grow_;
    double next = h * f;
    if (next < dt_min_) {
      if (e > tol_ && h <= dt_min_) fail(w, e, "exceeds the tolerance with the step already at dt_min");
      next = dt_min_;
    }
    return std::min(next, dt_max_);
  }

 private:
  // r_k *= q^k (k = 2..5): the same derivatives in the units of the new step.
  void rescale(double q, long m) {
    const double q2 = q * q, q3 = q2 * q, q4 = q3 * q, q5 = q4 * q;
    double *r2 = r_[0].data(), *r3 = r_[1].data(), *r4 = r_[2].data(), *r5 = r_[3].data();
    fracdem::parallel_for(m, [=](long k) {
      r2[k] *= q2;
      r3[k] *= q3;
      r4[k] *= q4;
      r5[k] *= q5;
    });
  }

  // Stops the run: names the step, the time and the coordinate with the
  // largest estimate (the first one in particle order, whatever the threads).
  [[noreturn]] void fail(const fracdem::World& w, double e, const char* what) const {
    const auto& P = w.particles;
    const std::size_t n = P.n;
    std::size_t k = 0;
    while (k + 1 < err_.size() && !(err_[k] >= e || !std::isfinite(err_[k]))) ++k;
    const std::size_t p = k % n, c = k / n;
    static const char* names[3] = {"x", "y", "rotation"};
    std::ostringstream os;
    os << "gear5: at step " << w.step << " (t = " << w.time << ") the local error estimate " << e << " (tolerance "
       << tol_ << ") " << what << " (dt = " << w.dt << ", dt_min = " << dt_min_ << "): particle " << p
       << ", coordinate " << names[c] << ", at (" << P.x[p] << ", " << P.y[p] << "), velocity (" << P.vx[p] << ", "
       << P.vy[p] << "). Likely cause: a contact or bond around this particle too stiff for the tolerance (its "
       << "period needs steps below dt_min), or a blow-up of the motion; raise integrator.tolerance or lower "
       << "integrator.dt_min if the stiffness is intended";
    throw std::runtime_error(os.str());
  }

  // The one-step amplification matrix A = (I + c gᵀ) P on the oscillator
  // (P the Pascal predictor, g the corrector's Δ = −(ωΔt)²/2 r0 − r2), and its
  // spectral radius as ‖A^(2^m)‖^(1/2^m) by repeated squaring (no eigen solver).
  static double spectral_radius(double wh, double c0) {
    const double c[6] = {c0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
    double P[6][6] = {}, A[6][6];
    for (int k = 0; k < 6; ++k) {
      double binom = 1;  // C(j, k) for j = k, k+1, …
      for (int j = k; j < 6; ++j) {
        P[k][j] = binom;
        binom = binom * (j + 1) / (j + 1 - k);
      }
    }
    const double g[6] = {-0.5 * wh * wh, 0, -1, 0, 0, 0};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        double gp = 0;
        for (int k = 0; k < 6; ++k) gp += g[k] * P[k][j];
        A[i][j] = P[i][j] + c[i] * gp;
      }
    double log_scale = 0;  // A^(2^m) = e^log_scale · A (normalised each time)
    const int squarings = 50;  // 2^50 steps: a Jordan block adds only log(n)/n ≈ 3e-14
    for (int m = 0; m < squarings; ++m) {
      double B[6][6] = {}, mx = 0;
      for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 6; ++k)
          for (int j = 0; j < 6; ++j) B[i][j] += A[i][k] * A[k][j];
      for (auto& row : B)
        for (double v : row) mx = std::max(mx, std::fabs(v));
      if (!(mx > 0)) return 0;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) A[i][j] = B[i][j] / mx;
      log_scale = 2 * log_scale + std::log(mx);
    }
    return std::exp(log_scale / std::ldexp(1.0, squarings));
  }
  static double find_limit(double c0) {
    double lo = 0.001, hi = 2.0;  // stable at lo for every c0 in [0, 1] used in practice
    if (spectral_radius(lo, c0) > 1 + 1e-9) return lo;
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      (spectral_radius(mid, c0) > 1 + 1e-9 ? hi : lo) = mid;
    }
    return lo;
  }

 public:
  // "r2".."r5", built by appending: "r" + std::to_string() trips GCC 12's -Wrestrict false positive.
  static std::string column_name(int k) {
    std::string name = "r";
    name += std::to_string(k + 2);
    return name;
  }
  // The Nordsieck values r2..r5 and the step they are scaled with carry the
  // motion's history: a restart without them would start a new predictor.
  void save(fracdem::CheckpointWriter& out) const override {
    out.put("h", h_);
    out.put("ncoord", static_cast<std::int64_t>(ncoord_));
    for (int k = 0; k < 4; ++k) out.put(column_name(k), r_[k]);
    out.put("err", err_);
  }
  void restore(const fracdem::CheckpointReader& in) override {
    h_ = in.scalar<double>("h");
    if (in.scalar<std::int64_t>("ncoord") != ncoord_)
      throw fracdem::CheckpointError(in.file() + ": gear5 integrated another number of coordinates per particle");
    for (int k = 0; k < 4; ++k) in.get(column_name(k), r_[k], static_cast<long long>(r_[k].size()));
    in.get("err", err_, static_cast<long long>(err_.size()));
  }

 private:
  double dt_, c0_;
  double limit_ = find_limit(c0_);
  bool adaptive_;
  double tol_, dt_min_, dt_max_, grow_, shrink_, safety_;
  bool reject_;
  int ncoord_ = 2;
  double h_ = 0;                // the step r2..r5 are scaled with
  std::vector<double> r_[4];    // r2..r5, coordinate-major: [x | y | θ]
  std::vector<double> err_;     // with tolerance: the last step's estimate per coordinate, same layout
  std::vector<double> saved_r_[4];  // r2..r5 at the start of the step (rejection)
  double saved_h_ = 0;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::integrator, "gear5", "1.2.0", Gear5,
               "Gear fifth-order predictor-corrector (six values), Wittel et al. Eq. 8, docs/physics.md \"Gear "
               "predictor–corrector, fifth order\"; adaptive step with tolerance")
