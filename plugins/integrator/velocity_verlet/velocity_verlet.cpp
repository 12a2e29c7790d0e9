// Velocity Verlet (docs/physics.md "Velocity Verlet"): symplectic, second order,
// stable for a harmonic mode while ω Δt < 2.
//   predict: v += a Δt/2; x += v Δt     correct: v += a Δt/2 (a at the new positions)
// A component with inverse mass 0 (prescribed by a loading) gets a = 0.

#include "fracdem/plugin.hpp"
#include "fracdem/parallel.hpp"

namespace {

class VelocityVerlet final : public fracdem::Integrator {
 public:
  explicit VelocityVerlet(const fracdem::Params& p) : dt_(p.number("dt")) {}
  static void describe(fracdem::Schema& s) {
    s.number("dt").unit("s").positive().required().doc("time step Δt");
  }
  double initial_dt() const override { return dt_; }
  bool integrates_rotations() const override { return true; }

  void predict(fracdem::World& w) override {
    auto& P = w.particles;
    const double h = w.dt, hh = 0.5 * w.dt;
    const long n = static_cast<long>(P.n);
    double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data();
    const double *fx = P.fx.data(), *fy = P.fy.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
    fracdem::parallel_for(n, [=](long p) {
      vx[p] += hh * fx[p] * imx[p];
      vy[p] += hh * fy[p] * imy[p];
      x[p] += h * vx[p];
      y[p] += h * vy[p];
    });
    if (P.has_rotations) {
      double *th = P.theta.data(), *om = P.omega.data();
      const double *tq = P.torque.data(), *ii = P.inv_inertia.data();
      fracdem::parallel_for(n, [=](long p) {
        om[p] += hh * tq[p] * ii[p];
        th[p] += h * om[p];
      });
    }
  }

  void correct(fracdem::World& w) override {
    auto& P = w.particles;
    const double hh = 0.5 * w.dt;
    const long n = static_cast<long>(P.n);
    double *vx = P.vx.data(), *vy = P.vy.data();
    const double *fx = P.fx.data(), *fy = P.fy.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
    fracdem::parallel_for(n, [=](long p) {
      vx[p] += hh * fx[p] * imx[p];
      vy[p] += hh * fy[p] * imy[p];
    });
    if (P.has_rotations) {
      double* om = P.omega.data();
      const double *tq = P.torque.data(), *ii = P.inv_inertia.data();
      fracdem::parallel_for(n, [=](long p) { om[p] += hh * tq[p] * ii[p]; });
    }
  }

 private:
  double dt_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::integrator, "velocity_verlet", "1.0.0", VelocityVerlet,
               "velocity Verlet, symplectic second order, docs/physics.md \"Velocity Verlet\"")
