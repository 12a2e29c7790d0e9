// Symplectic (semi-implicit) Euler, an integrator written outside the fracdem
// tree. With the forces F_n of the positions x_n,
//   v_{n+1} = v_n + Δt F_n / m,     x_{n+1} = x_n + Δt v_{n+1}
// and θ, ω the same way with the torque and the moment of inertia. First order,
// but symplectic: on an undamped harmonic oscillator of frequency ω the
// positions obey x_{n+1} − 2 x_n + x_{n−1} = −(ω Δt)² x_n, as Störmer–Verlet's
// do, so the energy stays bounded, the scheme is stable for ω Δt < 2, and it
// oscillates at ω̃ with sin(ω̃ Δt / 2) = ω Δt / 2.
//
// The contract (fracdem/plugin.hpp, Integrator): predict() advances positions
// and velocities to t + Δt with the forces of the last evaluation (the kernel
// then applies the boundary conditions and evaluates the forces at t + Δt),
// correct() would use those new forces (Euler needs nothing there). A
// prescribed component has inverse mass 0 and so no acceleration. The
// forces of the last evaluation are part of the kernel's checkpoint, and the
// scheme keeps nothing else: nothing to save.

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"

namespace {

class SymplecticEuler final : public fracdem::Integrator {
 public:
  explicit SymplecticEuler(const fracdem::Params& p) : dt_(p.number("dt")) {}
  static void describe(fracdem::Schema& s) { s.number("dt").unit("s").positive().required().doc("time step Δt"); }

  double initial_dt() const override { return dt_; }
  bool integrates_rotations() const override { return true; }
  double stability_limit() const override { return 2.0; }

  void predict(fracdem::World& w) override {
    auto& P = w.particles;
    const double h = w.dt;
    const long n = static_cast<long>(P.n);
    double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data();
    const double *fx = P.fx.data(), *fy = P.fy.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
    fracdem::parallel_for(n, [=](long p) {
      vx[p] += h * fx[p] * imx[p];
      vy[p] += h * fy[p] * imy[p];
      x[p] += h * vx[p];
      y[p] += h * vy[p];
    });
    if (P.has_rotations) {
      double *th = P.theta.data(), *om = P.omega.data();
      const double *tq = P.torque.data(), *ii = P.inv_inertia.data();
      fracdem::parallel_for(n, [=](long p) {
        om[p] += h * tq[p] * ii[p];
        th[p] += h * om[p];
      });
    }
  }

  void correct(fracdem::World&) override {}

 private:
  double dt_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::integrator, "symplectic_euler", "1.0.0", SymplecticEuler,
               "symplectic Euler: v += Δt F/m, then x += Δt v (out-of-tree example)")
