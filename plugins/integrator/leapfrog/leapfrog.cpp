// Leapfrog, kick-drift form with half-step velocities (docs/physics.md
// "Leapfrog"), the scheme YADE's NewtonIntegrator uses:
//   v(t + Δt/2) = v(t - Δt/2) + a(t) Δt,   x(t + Δt) = x(t) + v(t + Δt/2) Δt,
// and the same for θ and ω. Both halves run in predict(): the forces in the
// state are a(t), evaluated at the current positions in the previous stage III
// (or by the kernel before the first step), so the kick uses them before the
// drift moves the particles; correct() has nothing left to do. The state's
// velocity is therefore v(t - Δt/2) whenever the step is observed.
// The scene's initial velocities are v(0): the first kick is a half kick,
// v(Δt/2) = v(0) + a(0) Δt/2, which keeps the scheme second order (a full first
// kick would shift every velocity by a(0) Δt/2, a first-order error).
// A component with inverse mass 0 (prescribed by a loading) gets a = 0; the
// loading sets its position and velocity after the drift.

#include "fracdem/plugin.hpp"
#include "fracdem/parallel.hpp"

namespace {

class Leapfrog final : public fracdem::Integrator {
 public:
  explicit Leapfrog(const fracdem::Params& p) : dt_(p.number("dt")) {}
  static void describe(fracdem::Schema& s) {
    s.number("dt").unit("s").positive().required().doc("time step Δt");
  }
  double initial_dt() const override { return dt_; }
  bool integrates_rotations() const override { return true; }

  void init(fracdem::World& w) override {
    (void)w;
    first_ = true;
  }

  void predict(fracdem::World& w) override {
    auto& P = w.particles;
    const double h = w.dt, kick = first_ ? 0.5 * w.dt : w.dt;
    first_ = false;
    const long n = static_cast<long>(P.n);
    double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data();
    const double *fx = P.fx.data(), *fy = P.fy.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
    fracdem::parallel_for(n, [=](long p) {
      vx[p] += kick * fx[p] * imx[p];
      vy[p] += kick * fy[p] * imy[p];
      x[p] += h * vx[p];
      y[p] += h * vy[p];
    });
    if (P.has_rotations) {
      double *th = P.theta.data(), *om = P.omega.data();
      const double *tq = P.torque.data(), *ii = P.inv_inertia.data();
      fracdem::parallel_for(n, [=](long p) {
        om[p] += kick * tq[p] * ii[p];
        th[p] += h * om[p];
      });
    }
  }

  // The kick of the forces at t + Δt belongs to the next step's predict.
  void correct(fracdem::World& w) override { (void)w; }

  // Whether the first (half) kick is still to come.
  void save(fracdem::CheckpointWriter& out) const override { out.put("first", first_); }
  void restore(const fracdem::CheckpointReader& in) override { first_ = in.scalar<bool>("first"); }

 private:
  double dt_;
  bool first_ = true;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::integrator, "leapfrog", "1.0.0", Leapfrog,
               "leapfrog (kick-drift, half-step velocities, as in YADE), second order, "
               "docs/physics.md \"Leapfrog\"")
