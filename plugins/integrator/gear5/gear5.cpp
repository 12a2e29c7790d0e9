// Gear fifth-order predictor-corrector for second-order equations (seed Eq. 8,
// PHYSICS.md §3.1), six values per coordinate: r_k = Δt^k/k! d^k x/dt^k.
// r0 and r1 live in the state as x and v (r1 = v Δt); r2..r5 are kept here.
// Predict with the Pascal triangle, correct with Δ = a Δt²/2 - r2^p:
//   r_k += c_k Δ,  c = (c0, 251/360, 1, 11/18, 1/6, 1/60), c0 = 3/16 by default
// (3/20 for forces that depend on positions only, Allen & Tildesley).
// Fixed step for now; next_dt() is where the adaptive step will go (issue 5).

#include <vector>

#include "fracdem/plugin.hpp"
#include "fracdem/parallel.hpp"

namespace {

class Gear5 final : public fracdem::Integrator {
 public:
  explicit Gear5(const fracdem::Params& p) : dt_(p.number("dt")), c0_(p.number("c0")) {}
  static void describe(fracdem::Schema& s) {
    s.number("dt").unit("s").positive().required().doc("time step Δt");
    s.number("c0").unit("1").fallback(3.0 / 16.0).min(0).max(1).doc(
        "corrector coefficient c0: 3/16 with velocity-dependent forces (damping), 3/20 for position-only forces");
  }
  double initial_dt() const override { return dt_; }
  bool integrates_rotations() const override { return true; }

  void init(fracdem::World& w) override {
    auto& P = w.particles;
    ncoord_ = P.has_rotations ? 3 : 2;
    for (auto& r : r_) r.assign(ncoord_ * P.n, 0.0);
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
    const double h = w.dt, h2 = 0.5 * w.dt * w.dt, ih = 1.0 / w.dt;
    const double c0 = c0_, c1 = 251.0 / 360.0, c3 = 11.0 / 18.0, c4 = 1.0 / 6.0, c5 = 1.0 / 60.0;
    double* pos[3] = {P.x.data(), P.y.data(), P.has_rotations ? P.theta.data() : nullptr};
    double* vel[3] = {P.vx.data(), P.vy.data(), P.has_rotations ? P.omega.data() : nullptr};
    const double* frc[3] = {P.fx.data(), P.fy.data(), P.has_rotations ? P.torque.data() : nullptr};
    const double* inv[3] = {P.inv_mass_x.data(), P.inv_mass_y.data(),
                            P.has_rotations ? P.inv_inertia.data() : nullptr};
    (void)h;
    for (int c = 0; c < ncoord_; ++c) {
      double* x = pos[c];
      double* v = vel[c];
      const double* f = frc[c];
      const double* im = inv[c];
      double* r2 = r_[0].data() + c * n;
      double* r3 = r_[1].data() + c * n;
      double* r4 = r_[2].data() + c * n;
      double* r5 = r_[3].data() + c * n;
      fracdem::parallel_for(n, [=](long p) {
        const double d = h2 * f[p] * im[p] - r2[p];
        x[p] += c0 * d;
        v[p] += c1 * d * ih;
        r2[p] += d;
        r3[p] += c3 * d;
        r4[p] += c4 * d;
        r5[p] += c5 * d;
      });
    }
  }

 private:
  double dt_, c0_;
  int ncoord_ = 2;
  std::vector<double> r_[4];  // r2..r5, coordinate-major: [x | y | θ]
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::integrator, "gear5", "1.0.0", Gear5,
               "Gear fifth-order predictor-corrector (six values), seed Eq. 8, PHYSICS.md §3.1")
