// Loading pin (the wood fracture specimens of the paper of Wittel et al.: "single loading
// pins located at a distance from the specimen are connected via rigid elements
// to the vertical boundaries. The system is only loaded by moving the loading
// pins in opposite direction, allowing for rotations of the specimen, as cracks
// grow"). Any group of any model works the same way.
//
// Kinematics. The group's particles (members, e.g. a specimen's left boundary
// nodes) are joined by rigid links to a pin at the reference position P0 and
// form one rigid body with it. The pin moves at the prescribed velocity v,
// P(t) = P0 + v t (t: the load time the kernel passes), and the body turns
// freely about it by the angle φ:
//   x_k = P(t) + R(φ) (x0_k − P0),   v_k = v + ω_φ ẑ × (x_k − P(t)),
// and, when the scene has rotational degrees of freedom, θ_k = θ0_k + φ,
// ω_k = ω_φ (welded links, `joints: welded`, the default: a glued grip). With
// `joints: hinged` the links are pin-jointed at the nodes: θ_k stays free (its
// own dof, moved by the walls' moments and damped like any other), τ_k and I_k
// leave M and I below, and the grip clamps no wall end. Every prescribed component
// of the members (x, y, and θ when welded) has inverse mass or inertia 0. x_k is evaluated as
// x0_k + v t + (R(φ) − 1)(x0_k − P0) with cos φ − 1 = −2 sin²(φ/2), so at φ = 0
// the members sit exactly at x0_k + v t (a clamp), and the distances between
// members and to the pin are those of the reference to rounding.
//
// Dynamics of φ. The moment about the pin of what acts on the members,
//   M = Σ_k [(x_k − P_x) f_y,k − (y_k − P_y) f_x,k + τ_k]   (τ only with welded rotations),
// turns the body with the moment of inertia
//   I = Σ_k m_k |x0_k − P0|² (+ Σ_k I_k with welded rotations) + inertia.
// Once per step, in the boundary stage II.4, (φ, ω_φ) advance by symplectic
// Euler with the step's world.dt:
//   ω ← ω + dt (M/I − c ω),   φ ← φ + dt ω      (c: `damping`),
// M being the moment of the forces of the previous evaluation (stage III of the
// last step, at the positions of φ before the advance). Read as kick–drift, ω
// is the angular velocity at the half steps; the first kick, from the state at
// rest or moving at t = 0, is a half one (dt/2 in place of dt, as the kernel's
// leapfrog and velocity Verlet start), so φ is second order in dt from the
// start also when the body starts under a moment. The moment is read from
// the members' force slots when the step begins, not collected in a stage III
// add_forces of this loading: the kernel calls the loadings' add_forces in scene
// order, so a force loading listed after the pin would be missed there, while at
// the next boundary stage the slots hold the complete stage III sum (bonds,
// contacts, walls, every loading; gravity and viscous damping skip prescribed
// components, so neither is in it: the body's weight does not turn it — a force
// loading on the group can stand in for it — and its damping is `damping`).
// With the kernel's Verlet or leapfrog on the free particles, the coupled scheme
// is the kick–drift leapfrog of the lattice with the members welded to the body;
// the members' velocities carry the half-step ω_φ. (gear5 predicts and corrects
// the free particles as always and feeds the same scheme its forces.)
// Stability: a leapfrog stays stable while ω dt < 2 for every mode of the
// system it integrates. Welding the members to the body restricts the lattice to
// a subspace of its configurations, so by Rayleigh's principle no mode of the
// coupled system is faster than the fastest mode of the lattice with its
// boundary nodes free, which a time step chosen for the lattice resolves; the
// one degree of freedom the pin adds is the body's own mode — the specimen
// swinging about the pin against the lattice, ω_b² = k_φ / I with I ∝ (distance
// to the pin)² summed over the members — far below the lattice's frequencies.
// The explicit damping term needs c dt < 2 (|1 − c dt| < 1); the loading stops
// the run otherwise. With the scene's viscous damping γ, damping: γ damps the
// body exactly like the free particles (−γ Σ m r² ω = −γ I ω without extra
// inertia): mass-proportional damping of the whole system.
//
// Idempotence. apply() may run several times at one step: prepare, the
// quasi-static strain probe at τ = 1 and τ = 0, affine increments, a step an
// adaptive integrator rejected and redoes. φ advances only when world.step
// differs from that of the last advance; at the same step the body is placed
// from the stored state at the time asked for. A rejected step comes back with
// the same step number and another clock (the kernel restores the clock and
// takes a smaller dt): the advance is then redone from the state before it with
// the new dt and the moment of the first try. The probe runs before the first
// step and changes no angle.
//
// Quasi-static runs. The load clock jumps by one increment per load step and
// stands still while the specimen relaxes; the rotation keeps integrating with
// world.dt meanwhile, so the specimen turns into moment balance while the pin
// holds still. The driver's hold_prescribed() zeroes the velocity of every
// prescribed component after each boundary stage: the members then carry no
// velocity (their positions still follow φ), so the kinetic energy that decides
// relaxation does not contain the body's own ½ I ω² — only the motion it drives
// in the free particles. Give the body `damping` (its motion is not damped by
// the kernel) and a tight kinetic_energy_ratio.
//
// Load measurement. The force the pin transmits is the sum of the members'
// forces (what the specimen pulls on them; the pin supplies its negative). The
// members are this loading's members, so the kernel's two-group load
// measurement (the observable `load`, from the outermost loading groups along
// measure.axis) picks it up with nothing done here. The kernel's strain is the
// members' mean displacement over the gauge length, the rotation included: in
// a quasi-static run the driver probes the rate at φ = 0, so strain_step sets
// the pins' stretch per load step ((v_R − v_L) Δτ / gauge), while the recorded
// strain is that of the specimen's boundaries, which departs from it as the
// specimen turns (the pins themselves move by v t).
//
// What the kernel does not see: the body's moment balance is not part of the
// residual force of stop.residual_force (it counts free components only), and
// kinetic_energy contains the members' ½ m |v_k|² (and ½ I_k ω² with
// rotations) but not the ½ inertia ω² of the `inertia` parameter.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"

namespace {

using fracdem::Vec2;

class PinLoading final : public fracdem::Loading {
 public:
  explicit PinLoading(const fracdem::Params& p)
      : group_(p.group("group")),
        pin_(p.vec2("pin")),
        v_(p.vec2("v")),
        rotates_(p.boolean("rotation")),
        damping_(p.number("damping")),
        extra_inertia_(p.number("inertia")),
        hinged_(p.string("joints") == "hinged"),
        where_(p.where()) {}

  static void describe(fracdem::Schema& s) {
    s.group("group").required().doc(
        "particles joined by rigid links to the pin (e.g. a specimen's boundary nodes), by name or reference position");
    s.vec2("pin").unit("m").required().doc("reference position [x, y] of the loading pin P0");
    s.vec2("v").unit("m/s").required().doc("prescribed velocity of the pin: P(t) = P0 + v t");
    s.string("joints").fallback(std::string("welded")).choices({"welded", "hinged"}).doc(
        "how the links hold the members: welded fixes their rotations to the body's (a glued grip); hinged "
        "leaves them free (links pin-jointed at the nodes), so the grip clamps no wall end");
    s.boolean("rotation").fallback(true).doc(
        "true: the group turns freely about the pin as one rigid body; false: φ = 0, a rigid clamp through the pin");
    s.number("damping").unit("1/s").non_negative().fallback(0.0).doc(
        "damping rate c of the rotation (ω̇ = M/I − c ω); the scene's viscous gamma damps it like the free particles");
    s.number("inertia").unit("kg m^2").non_negative().fallback(0.0).doc(
        "moment of inertia of pin and links about the pin, added to Σ m |x0 − P0|² of the group");
  }

  bool prescribes_motion() const override { return true; }
  double steady_from() const override {
    return (v_.x == 0 && v_.y == 0) ? 0.0 : std::numeric_limits<double>::infinity();
  }

  void init(fracdem::World& w) override {
    select(w, group_, where_);
    auto& P = w.particles;
    rot_dofs_ = P.has_rotations && !hinged_;  // the members' rotations belong to the body
    dx_.resize(members_.size());
    dy_.resize(members_.size());
    I_ = extra_inertia_;
    double reach = 0, scale = std::hypot(pin_.x, pin_.y);
    for (std::size_t k = 0; k < members_.size(); ++k) {
      const auto p = members_[k];
      dx_[k] = P.x0[p] - pin_.x;
      dy_[k] = P.y0[p] - pin_.y;
      const double r2 = dx_[k] * dx_[k] + dy_[k] * dy_[k];
      reach = std::max(reach, std::sqrt(r2));
      scale = std::max(scale, std::hypot(P.x0[p], P.y0[p]));
      I_ += P.mass[p] * r2;
      if (rot_dofs_) I_ += P.inertia[p];
      P.inv_mass_x[p] = 0.0;  // the pin, not the forces, moves the members
      P.inv_mass_y[p] = 0.0;
      if (rot_dofs_) P.inv_inertia[p] = 0.0;
    }
    if (!(reach > 1e-12 * std::max(scale, std::numeric_limits<double>::min()))) {
      std::ostringstream os;
      os.precision(17);
      os << where_ << ".pin: [" << pin_.x << ", " << pin_.y << "] coincides with every particle of " << where_
         << ".group (" << members_.size() << " selected): the rigid links have no length, so the pin cannot "
         << "carry the group's moment; put the pin at a distance from the group (Wittel et al.'s loading pins sit off "
         << "the specimen) or clamp the group with a velocity loading";
      throw std::runtime_error(os.str());
    }
  }

  void apply(fracdem::World& w, double t) override {
    if (rotates_) {
      if (damping_ * w.dt >= 2.0) {
        std::ostringstream os;
        os << where_ << ".damping: c dt = " << damping_ << " × " << w.dt << " = " << damping_ * w.dt
           << " >= 2: the explicit damping of the rotation would amplify it; lower damping below 2/dt = "
           << 2.0 / w.dt << " 1/s (a quasi-static relaxation wants about the scene's viscous gamma)";
        throw std::runtime_error(os.str());
      }
      if (w.step != advanced_step_) {
        // A new step: the force slots hold the last stage III at the current φ.
        phi_before_ = phi_, omega_before_ = omega_;
        moment_ = moment(w);
        kick_ = advanced_step_ == 0 ? 0.5 : 1.0;  // the first kick is a half one
        advance(w.dt);
        advanced_step_ = w.step, advanced_time_ = w.time;
      } else if (w.time != advanced_time_) {
        // The same step again at another clock: rejected and redone with a smaller dt.
        phi_ = phi_before_, omega_ = omega_before_;
        advance(w.dt);
        advanced_time_ = w.time;
      }
    }
    place(w, t);
  }

 private:
  // Moment about the pin of the forces in the members' slots, with the lever
  // arms of the current angle (the positions those forces were evaluated at).
  double moment(const fracdem::World& w) const {
    const auto& P = w.particles;
    const double s = std::sin(phi_), c = std::cos(phi_);
    double M = 0;
    for (std::size_t k = 0; k < members_.size(); ++k) {
      const auto p = members_[k];
      const double rx = c * dx_[k] - s * dy_[k], ry = s * dx_[k] + c * dy_[k];
      M += rx * P.fy[p] - ry * P.fx[p];
      if (rot_dofs_) M += P.torque[p];
    }
    return M;
  }

  void advance(double dt) {
    omega_ += kick_ * dt * (moment_ / I_ - damping_ * omega_);
    phi_ += dt * omega_;
  }

  void place(fracdem::World& w, double t) const {
    auto& P = w.particles;
    const double h = std::sin(0.5 * phi_);
    const double cm1 = -2.0 * h * h, s = std::sin(phi_);  // cos φ − 1, sin φ
    const double ux = v_.x * t, uy = v_.y * t;
    for (std::size_t k = 0; k < members_.size(); ++k) {
      const auto p = members_[k];
      const double ex = cm1 * dx_[k] - s * dy_[k], ey = s * dx_[k] + cm1 * dy_[k];  // (R − 1) d
      P.x[p] = P.x0[p] + ux + ex;
      P.y[p] = P.y0[p] + uy + ey;
      P.vx[p] = v_.x - omega_ * (dy_[k] + ey);  // ω ẑ × R d
      P.vy[p] = v_.y + omega_ * (dx_[k] + ex);
      if (rot_dofs_) P.theta[p] = P.theta0[p] + phi_, P.omega[p] = omega_;
    }
  }

  fracdem::GroupSelector group_;
  Vec2 pin_, v_;
  bool rotates_;
  double damping_, extra_inertia_;
  bool hinged_;
  std::string where_;
  bool rot_dofs_ = false;  // rotational dofs exist and the joints weld them to the body
  std::vector<double> dx_, dy_;  // x0_k − P0 of every member
  double I_ = 0;
  double phi_ = 0, omega_ = 0;                  // after the last advance
  double phi_before_ = 0, omega_before_ = 0;    // before it (a redone step restarts here)
  // The pin's own degree of freedom (the rotation of the rigid group) and the
  // state of its leapfrog advance.
 public:
  void save(fracdem::CheckpointWriter& out) const override {
    out.put("phi", phi_), out.put("omega", omega_), out.put("phi_before", phi_before_);
    out.put("omega_before", omega_before_), out.put("moment", moment_), out.put("kick", kick_);
    out.put("advanced_step", advanced_step_), out.put("advanced_time", advanced_time_);
  }
  void restore(const fracdem::CheckpointReader& in) override {
    phi_ = in.scalar<double>("phi"), omega_ = in.scalar<double>("omega");
    phi_before_ = in.scalar<double>("phi_before"), omega_before_ = in.scalar<double>("omega_before");
    moment_ = in.scalar<double>("moment"), kick_ = in.scalar<double>("kick");
    advanced_step_ = in.scalar<std::int64_t>("advanced_step"), advanced_time_ = in.scalar<double>("advanced_time");
  }

 private:
  double moment_ = 0;                           // the moment that advance used
  double kick_ = 0.5;                           // its kick in steps: 1/2 for the first
  std::int64_t advanced_step_ = 0;              // world.step of the last advance (none before step 1)
  double advanced_time_ = 0;                    // world.time of the last advance
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::loading, "pin", "1.0.0", PinLoading,
               "loading pin: a group joined by rigid links to a pin moving at a prescribed velocity, free to rotate about it")
