// Built-in loadings: prescribed velocity and prescribed (ramped) displacement.

#include "builtin.hpp"
#include "prescribed_motion.hpp"

namespace fracdem {
namespace {

// u(t) = v t: a constant-rate pull, the usual way to load a fracture test.
class VelocityLoading final : public PrescribedMotion {
 public:
  explicit VelocityLoading(const Params& p) : PrescribedMotion(p), v_(p.vec2("v")) {}
  static void describe(Schema& s) {
    describe_common(s);
    s.vec2("v").unit("m/s").required().doc("prescribed velocity [vx, vy]; [0, 0] clamps the group");
  }
  void apply(World& w, double t) override { set(w, Vec2{v_.x * t, v_.y * t}, v_); }

 private:
  Vec2 v_;
};

// u(t) = u min(t / ramp_time, 1): reaches u at ramp_time and holds it.
class DisplacementLoading final : public PrescribedMotion {
 public:
  explicit DisplacementLoading(const Params& p)
      : PrescribedMotion(p), u_(p.vec2("u")), ramp_(p.number("ramp_time")) {}
  static void describe(Schema& s) {
    describe_common(s);
    s.vec2("u").unit("m").required().doc("final displacement [ux, uy] of the group");
    s.number("ramp_time").unit("s").positive().required().doc("time over which u is applied linearly");
  }
  void apply(World& w, double t) override {
    const double f = t < ramp_ ? t / ramp_ : 1.0;
    const Vec2 v = t < ramp_ ? Vec2{u_.x / ramp_, u_.y / ramp_} : Vec2{0, 0};
    set(w, Vec2{u_.x * f, u_.y * f}, v);
  }

 private:
  Vec2 u_;
  double ramp_;
};

}  // namespace
}  // namespace fracdem

using fracdem::DisplacementLoading;
using fracdem::VelocityLoading;
FRACDEM_BUILTIN(fracdem::family::loading, "velocity", "1.0.0", VelocityLoading,
                "prescribed constant velocity of a particle group")
FRACDEM_BUILTIN(fracdem::family::loading, "displacement", "1.0.0", DisplacementLoading,
                "prescribed displacement of a particle group, ramped linearly")
