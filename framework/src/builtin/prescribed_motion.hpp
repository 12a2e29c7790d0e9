#pragma once
// Shared part of the loadings that prescribe the motion of a particle group:
// group selection and the choice of components (x, y and the rotation t).

#include <string>

#include "fracdem/plugin.hpp"

namespace fracdem {

class PrescribedMotion : public Loading {
 public:
  explicit PrescribedMotion(const Params& p)
      : group_(p.group("group")), dofs_(p.string("dofs")), where_(p.where()) {}

  static void describe_common(Schema& s) {
    s.group("group").required().doc("particles whose motion is prescribed, chosen by name or reference position");
    s.string("dofs").fallback(std::string("xy")).choices({"xy", "x", "y", "xyt", "xt", "yt", "t"}).doc(
        "components prescribed (t: the rotation); the others stay free, e.g. x for free lateral "
        "contraction, xyt for a clamp");
  }

  // Prescribing the rotation needs rotational degrees of freedom.
  Needs needs() const override { return {ft()}; }

  void init(World& w) override {
    select(w, group_, where_);
    auto& P = w.particles;
    for (auto p : members_) {
      if (fx()) P.inv_mass_x[p] = 0.0;  // the loading, not the forces, moves this component
      if (fy()) P.inv_mass_y[p] = 0.0;
      if (ft()) P.inv_inertia[p] = 0.0;
    }
  }

 protected:
  bool fx() const { return dofs_.find('x') != std::string::npos; }
  bool fy() const { return dofs_.find('y') != std::string::npos; }
  bool ft() const { return dofs_.find('t') != std::string::npos; }
  // Sets the prescribed components to reference + (u, rotation), velocity (v, omega).
  void set(World& w, Vec2 u, Vec2 v, double rotation, double omega) {
    auto& P = w.particles;
    for (auto p : members_) {
      if (fx()) P.x[p] = P.x0[p] + u.x, P.vx[p] = v.x;
      if (fy()) P.y[p] = P.y0[p] + u.y, P.vy[p] = v.y;
      if (ft()) P.theta[p] = P.theta0[p] + rotation, P.omega[p] = omega;
    }
  }

 private:
  GroupSelector group_;
  std::string dofs_;
  std::string where_;
};

}  // namespace fracdem
