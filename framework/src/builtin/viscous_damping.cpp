// Built-in viscous damping F = -γ m v on every free component: it drains
// kinetic energy for quasi-static runs without touching prescribed motion.

#include "builtin.hpp"
#include "fracdem/parallel.hpp"

namespace fracdem {
namespace {

class ViscousDamping final : public ForceField {
 public:
  explicit ViscousDamping(const Params& p) : gamma_(p.number("gamma")) {}
  static void describe(Schema& s) {
    s.number("gamma").unit("1/s").non_negative().required().doc(
        "damping rate γ in F = -γ m v (critical for a mode ω at γ = 2ω)");
  }
  void add_forces(World& w) override {
    auto& P = w.particles;
    const long n = static_cast<long>(P.n);
    const double g = gamma_;
    const double *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data(), *m = P.mass.data();
    const double *vx = P.vx.data(), *vy = P.vy.data();
    double *fx = P.fx.data(), *fy = P.fy.data();
    fracdem::parallel_for(n, [=](long p) {
      // A prescribed component (inverse mass 0) keeps its force unpolluted:
      // that force is the reaction the boundary measures.
      if (imx[p] != 0.0) fx[p] -= g * m[p] * vx[p];
      if (imy[p] != 0.0) fy[p] -= g * m[p] * vy[p];
    });
    if (P.has_rotations) {
      const double *ii = P.inv_inertia.data(), *I = P.inertia.data(), *om = P.omega.data();
      double* tq = P.torque.data();
      fracdem::parallel_for(n, [=](long p) {
        if (ii[p] != 0.0) tq[p] -= g * I[p] * om[p];
      });
    }
  }

 private:
  double gamma_;
};

}  // namespace
}  // namespace fracdem

using fracdem::ViscousDamping;
FRACDEM_BUILTIN(fracdem::family::damping, "viscous", "1.0.0", ViscousDamping, "viscous damping F = -γ m v")
