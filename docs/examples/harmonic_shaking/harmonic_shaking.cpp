// Harmonic shaking of a group, a loading written outside the fracdem tree: the
// prescribed components of every member follow
//   x(t) = x0 + A_x sin(2π f t + φ),   y(t) = y0 + A_y sin(2π f t + φ),
//   v(t) = 2π f A cos(2π f t + φ)
// (a shaker table; a fatigue test at fixed amplitude). A mass m on a spring k
// whose far end is shaken so, with the kernel's viscous damping −γ m v, settles
// at the amplitude |X| = |A| / √((1 − r²)² + (2 ζ r)²), r = 2π f / ω0,
// ω0 = √(k/m), ζ = γ / (2 ω0) (the test checks it).
//
// The contract (fracdem/plugin.hpp, Loading): init() selects the members on
// the built world and gives each prescribed component inverse mass 0, so no
// integrator accelerates it and the force on it is the reaction; apply(w, t)
// runs after the integrator's predictor (stage II.4) with the load clock t and
// sets position and velocity. steady_from() is infinity: the loading never
// stops changing, so a static-equilibrium stop never fires while it shakes.
// It keeps nothing that changes during a run: nothing to save in a checkpoint.

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "fracdem/plugin.hpp"

namespace {

class HarmonicShaking final : public fracdem::Loading {
 public:
  explicit HarmonicShaking(const fracdem::Params& p)
      : group_(p.group("group")), amp_(p.vec2("amplitude")), omega_(2 * std::numbers::pi * p.number("frequency")),
        phase_(p.number("phase")), x_(p.string("dofs") != "y"), y_(p.string("dofs") != "x"), where_(p.where()) {}

  static void describe(fracdem::Schema& s) {
    s.group("group").required().doc("particles shaken, chosen by name or reference position");
    s.vec2("amplitude").unit("m").required().doc("amplitude [A_x, A_y] of the displacement");
    s.number("frequency").unit("1/s").positive().required().doc("frequency f");
    s.number("phase").unit("rad").fallback(0.0).doc("phase φ at t = 0");
    s.string("dofs").fallback(std::string("xy")).choices({"x", "y", "xy"}).doc(
        "components prescribed; the others stay free");
  }

  void init(fracdem::World& w) override {
    select(w, group_, where_);
    auto& P = w.particles;
    for (std::uint32_t p : members_) {
      if (x_) P.inv_mass_x[p] = 0.0;
      if (y_) P.inv_mass_y[p] = 0.0;
    }
  }

  void apply(fracdem::World& w, double t) override {
    auto& P = w.particles;
    const double s = std::sin(omega_ * t + phase_), c = std::cos(omega_ * t + phase_);
    for (std::uint32_t p : members_) {
      if (x_) P.x[p] = P.x0[p] + amp_.x * s, P.vx[p] = omega_ * amp_.x * c;
      if (y_) P.y[p] = P.y0[p] + amp_.y * s, P.vy[p] = omega_ * amp_.y * c;
    }
  }

  double steady_from() const override { return std::numeric_limits<double>::infinity(); }

 private:
  fracdem::GroupSelector group_;
  fracdem::Vec2 amp_;
  double omega_, phase_;
  bool x_, y_;
  std::string where_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::loading, "harmonic_shaking", "1.0.0", HarmonicShaking,
               "a group shaken harmonically, x = x0 + A sin(2π f t + φ) (out-of-tree example)")
