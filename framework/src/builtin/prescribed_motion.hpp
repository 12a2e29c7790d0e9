#pragma once
// Shared part of the loadings that prescribe the motion of a particle group:
// group selection from reference positions and the choice of components.

#include <stdexcept>
#include <string>

#include "fracdem/plugin.hpp"

namespace fracdem {

class PrescribedMotion : public Loading {
 public:
  explicit PrescribedMotion(const Params& p)
      : group_(p.group("group")), dofs_(p.string("dofs")), where_(p.where()) {}

  static void describe_common(Schema& s) {
    s.group("group").required().doc("particles whose motion is prescribed, chosen by reference position");
    s.string("dofs").fallback(std::string("xy")).choices({"xy", "x", "y"}).doc(
        "components prescribed; the others stay free (e.g. x for free lateral contraction)");
  }

  void init(World& w) override {
    auto& P = w.particles;
    for (std::size_t p = 0; p < P.n; ++p)
      if (group_.contains(P.x0[p], P.y0[p])) members_.push_back(static_cast<std::uint32_t>(p));
    if (members_.empty())
      throw std::runtime_error(where_ + ".group: selects no particle; check the bounds against the model's extent");
    for (auto p : members_) {
      if (fx()) P.inv_mass_x[p] = 0.0;  // the loading, not the forces, moves this component
      if (fy()) P.inv_mass_y[p] = 0.0;
    }
  }

 protected:
  bool fx() const { return dofs_ != "y"; }
  bool fy() const { return dofs_ != "x"; }
  // Sets the prescribed components to reference + u, velocity v.
  void set(World& w, Vec2 u, Vec2 v) {
    auto& P = w.particles;
    for (auto p : members_) {
      if (fx()) P.x[p] = P.x0[p] + u.x, P.vx[p] = v.x;
      if (fy()) P.y[p] = P.y0[p] + u.y, P.vy[p] = v.y;
    }
  }

 private:
  GroupSelector group_;
  std::string dofs_;
  std::string where_;
};

}  // namespace fracdem
