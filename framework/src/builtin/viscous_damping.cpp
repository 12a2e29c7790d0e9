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
#pragma omp parallel for schedule(static) if (n > fracdem::kParallelGrain)
    for (long p = 0; p < n; ++p) {
      // A prescribed component (inverse mass 0) keeps its force unpolluted:
      // that force is the reaction the boundary measures.
      if (P.inv_mass_x[p] != 0.0) P.fx[p] -= g * P.mass[p] * P.vx[p];
      if (P.inv_mass_y[p] != 0.0) P.fy[p] -= g * P.mass[p] * P.vy[p];
    }
    if (P.has_rotations)
      for (long p = 0; p < n; ++p)
        if (P.inv_inertia[p] != 0.0) P.torque[p] -= g * P.inertia[p] * P.omega[p];
  }

 private:
  double gamma_;
};

}  // namespace
}  // namespace fracdem

using fracdem::ViscousDamping;
FRACDEM_BUILTIN(fracdem::family::damping, "viscous", "1.0.0", ViscousDamping, "viscous damping F = -γ m v")
