// Built-in loadings: prescribed velocity, prescribed (ramped) displacement and
// rotation, and a force (and moment) on a group.

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "builtin.hpp"
#include "prescribed_motion.hpp"

namespace fracdem {
namespace {

// u(t) = v t, rotation ω t: a constant-rate pull, the usual way to load a fracture test.
class VelocityLoading final : public PrescribedMotion {
 public:
  explicit VelocityLoading(const Params& p)
      : PrescribedMotion(p), v_(p.vec2("v")), omega_(p.number("omega")) {
    if (omega_ != 0.0 && !ft())
      throw std::runtime_error(p.where() + ".omega: prescribes a rotation, but dofs '" + p.string("dofs") +
                               "' has no t: add t to dofs (e.g. xyt) or drop omega");
  }
  static void describe(Schema& s) {
    describe_common(s);
    s.vec2("v").unit("m/s").required().doc("prescribed velocity [vx, vy]; [0, 0] clamps the group");
    s.number("omega").unit("rad/s").fallback(0.0).doc("prescribed angular velocity (with t in dofs)");
  }
  void apply(World& w, double t) override { set(w, Vec2{v_.x * t, v_.y * t}, v_, omega_ * t, omega_); }
  double steady_from() const override {
    return (v_.x == 0 && v_.y == 0 && omega_ == 0) ? 0.0 : std::numeric_limits<double>::infinity();
  }

 private:
  Vec2 v_;
  double omega_;
};

// u(t) = u min(t / ramp_time, 1), likewise the rotation: reaches its value at
// ramp_time and holds it.
class DisplacementLoading final : public PrescribedMotion {
 public:
  explicit DisplacementLoading(const Params& p)
      : PrescribedMotion(p), u_(p.vec2("u")), theta_(p.number("rotation")), ramp_(p.number("ramp_time")) {
    if (theta_ != 0.0 && !ft())
      throw std::runtime_error(p.where() + ".rotation: prescribes a rotation, but dofs '" + p.string("dofs") +
                               "' has no t: add t to dofs (e.g. xyt) or drop rotation");
  }
  static void describe(Schema& s) {
    describe_common(s);
    s.vec2("u").unit("m").required().doc("final displacement [ux, uy] of the group");
    s.number("rotation").unit("rad").fallback(0.0).doc("final rotation of the group's particles (with t in dofs)");
    s.number("ramp_time").unit("s").positive().required().doc("time over which u is applied linearly");
  }
  void apply(World& w, double t) override {
    const bool ramping = t < ramp_;
    const double f = ramping ? t / ramp_ : 1.0;
    const Vec2 v = ramping ? Vec2{u_.x / ramp_, u_.y / ramp_} : Vec2{0, 0};
    set(w, Vec2{u_.x * f, u_.y * f}, v, theta_ * f, ramping ? theta_ / ramp_ : 0.0);
  }
  double steady_from() const override { return ramp_; }

 private:
  Vec2 u_;
  double theta_, ramp_;
};

// Homogeneous stretch of a group along an axis: u = ε(t) (x0 − c) with
// ε(t) = strain_rate t about the centre c (the middle of the group's reference
// extent unless given): stiff sub-laminates (rails) stretched with the
// specimen, a strain-controlled test without end effects in the device.
// The stress it reports is the reaction work-conjugate to ε over the volume,
// σ = Σ R_p (x0_p − c) / V with R = −f the force the device supplies and V the
// model's volume section_x × section_y (unit thickness): dW = δε Σ R_p (x0_p − c)
// = σ V δε, so for a linear body in equilibrium σ ε V / 2 = E_pot (Clapeyron).
class StretchLoading final : public Loading {
 public:
  explicit StretchLoading(const Params& p)
      : group_(p.group("group")), axis_(p.string("axis") == "y" ? 1 : 0), rate_(p.number("strain_rate")),
        hold_other_(p.string("dofs") == "xy"), where_(p.where()) {
    if (p.has("center")) center_ = p.number("center"), has_center_ = true;
  }
  static void describe(Schema& s) {
    s.group("group").required().doc("particles stretched, chosen by name or reference position");
    s.string("axis").fallback(std::string("x")).choices({"x", "y"}).doc("direction of the stretch");
    s.number("strain_rate").unit("1/s").required().doc(
        "ε̇: the imposed strain is ε̇ t (in a quasi-static run only its sign and the ratios to other loadings matter)");
    s.number("center").unit("m").doc("fixed point c of the stretch along the axis; default: middle of the group's extent");
    s.string("dofs").fallback(std::string("xy")).choices({"xy", "axis"}).doc(
        "xy: the other component is held at its reference too; axis: only the stretch direction is prescribed");
  }
  void init(World& w) override {
    select(w, group_, where_);
    auto& P = w.particles;
    const auto& ref = axis_ ? P.y0 : P.x0;
    double lo = 1e300, hi = -1e300;
    for (auto p : members_) lo = std::min(lo, ref[p]), hi = std::max(hi, ref[p]);
    if (!(hi > lo))
      throw std::runtime_error(where_ + ".group: all its particles sit at one " + (axis_ ? "y" : "x") +
                               "; a stretch needs an extent along its axis");
    if (!has_center_) center_ = 0.5 * (lo + hi);
    for (auto p : members_) {
      (axis_ ? P.inv_mass_y : P.inv_mass_x)[p] = 0.0;
      if (hold_other_) (axis_ ? P.inv_mass_x : P.inv_mass_y)[p] = 0.0;
    }
  }
  void apply(World& w, double t) override {
    auto& P = w.particles;
    const double e = rate_ * t;
    auto& pos = axis_ ? P.y : P.x;
    auto& vel = axis_ ? P.vy : P.vx;
    const auto& ref = axis_ ? P.y0 : P.x0;
    auto& opos = axis_ ? P.x : P.y;
    auto& ovel = axis_ ? P.vx : P.vy;
    const auto& oref = axis_ ? P.x0 : P.y0;
    for (auto p : members_) {
      pos[p] = ref[p] + e * (ref[p] - center_);
      vel[p] = rate_ * (ref[p] - center_);
      if (hold_other_) opos[p] = oref[p], ovel[p] = 0.0;
    }
  }
  double steady_from() const override { return rate_ == 0 ? 0.0 : std::numeric_limits<double>::infinity(); }
  bool imposes_strain() const override { return true; }
  double imposed_strain(double t) const override { return rate_ * t; }
  double imposed_stress(const World& w) const override {
    const auto& P = w.particles;
    const auto& f = axis_ ? P.fy : P.fx;
    const auto& ref = axis_ ? P.y0 : P.x0;
    double g = 0;
    for (auto p : members_) g -= f[p] * (ref[p] - center_);
    return g / (w.section_x * w.section_y);
  }
  int strain_axis() const override { return axis_; }
  double strain_center() const override { return center_; }

 private:
  GroupSelector group_;
  int axis_;
  double rate_;
  bool hold_other_;
  double center_ = 0;
  bool has_center_ = false;
  std::string where_;
};

// An external force F (and moment M) on a group, ramped over ramp_time (0: at once).
// `total` splits F and M equally over the members; `each` applies them to every member.
class ForceLoading final : public Loading {
 public:
  explicit ForceLoading(const Params& p)
      : group_(p.group("group")), F_(p.vec2("F")), M_(p.number("moment")), ramp_(p.number("ramp_time")),
        each_(p.string("per") == "particle"), where_(p.where()) {}
  static void describe(Schema& s) {
    s.group("group").required().doc("particles that carry the load, chosen by name or reference position");
    s.vec2("F").unit("N").required().doc("force [Fx, Fy] (per unit thickness)");
    s.number("moment").unit("N m").fallback(0.0).doc("moment about z; needs rotational degrees of freedom");
    s.number("ramp_time").unit("s").non_negative().fallback(0.0).doc("time over which the load rises linearly; 0: at once");
    s.string("per").fallback(std::string("group")).choices({"group", "particle"}).doc(
        "group: F and moment are the totals, split equally; particle: every member gets them");
  }
  Needs needs() const override { return {M_ != 0.0}; }
  bool prescribes_motion() const override { return false; }
  double steady_from() const override { return ramp_; }
  bool adds_forces() const override { return true; }
  void init(World& w) override {
    select(w, group_, where_);
    share_ = each_ ? 1.0 : 1.0 / static_cast<double>(members_.size());
  }
  void add_forces(World& w, double t) override {
    const double f = (ramp_ > 0 && t < ramp_) ? t / ramp_ : 1.0;
    auto& P = w.particles;
    const double s = f * share_;
    for (auto p : members_) {
      P.fx[p] += s * F_.x;
      P.fy[p] += s * F_.y;
      if (M_ != 0.0) P.torque[p] += s * M_;
    }
  }

 private:
  GroupSelector group_;
  Vec2 F_;
  double M_, ramp_, share_ = 1.0;
  bool each_;
  std::string where_;
};

// Gives a group a velocity (and angular velocity) at t = 0 and leaves it free:
// projectiles, impact tests, thermalised gases.
class InitialVelocity final : public Loading {
 public:
  explicit InitialVelocity(const Params& p)
      : group_(p.group("group")), v_(p.vec2("v")), omega_(p.number("omega")), where_(p.where()) {}
  static void describe(Schema& s) {
    s.group("group").required().doc("particles that start moving, chosen by name or reference position");
    s.vec2("v").unit("m/s").required().doc("initial velocity [vx, vy]");
    s.number("omega").unit("rad/s").fallback(0.0).doc("initial angular velocity; needs rotational degrees of freedom");
  }
  Needs needs() const override { return {omega_ != 0.0}; }
  bool prescribes_motion() const override { return false; }
  void init(World& w) override {
    select(w, group_, where_);
    auto& P = w.particles;
    for (auto p : members_) {
      P.vx[p] = v_.x;
      P.vy[p] = v_.y;
      if (omega_ != 0.0) P.omega[p] = omega_;
    }
  }

 private:
  GroupSelector group_;
  Vec2 v_;
  double omega_;
  std::string where_;
};

}  // namespace
}  // namespace fracdem

using fracdem::DisplacementLoading;
using fracdem::ForceLoading;
using fracdem::InitialVelocity;
using fracdem::StretchLoading;
using fracdem::VelocityLoading;
FRACDEM_BUILTIN(fracdem::family::loading, "velocity", "1.1.0", VelocityLoading,
                "prescribed constant velocity (and angular velocity) of a particle group")
FRACDEM_BUILTIN(fracdem::family::loading, "displacement", "1.1.0", DisplacementLoading,
                "prescribed displacement (and rotation) of a particle group, ramped linearly")
FRACDEM_BUILTIN(fracdem::family::loading, "stretch", "1.0.0", StretchLoading,
                "homogeneous stretch u = ε̇ t (x0 − c) of a particle group along an axis (rails, strain control)")
FRACDEM_BUILTIN(fracdem::family::loading, "force", "1.0.0", ForceLoading,
                "external force and moment on a particle group, optionally ramped")
FRACDEM_BUILTIN(fracdem::family::loading, "initial_velocity", "1.0.0", InitialVelocity,
                "initial velocity (and angular velocity) of a particle group, free afterwards")
