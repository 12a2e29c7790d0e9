// The loading pin (models/pin/pin.cpp): a group joined by rigid links to a pin
// that moves at a prescribed velocity and lets the group turn about it, as the
// loading pins of Wittel et al.'s wood specimens. Rigid kinematics, the rotation's
// dynamics against exact solutions (the pendulum's elliptic-integral period,
// the damped decay), its bookkeeping within a step, moment balance of a lattice
// specimen after quasi-static relaxation, and the errors.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::build;
using fracdem::test::num;

namespace {

std::string build_error(const std::string& text) {
  try {
    auto b = build(text);
    b.sim->prepare();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A fresh pin from a scene block, for calling apply() by hand.
std::unique_ptr<fracdem::Loading> instance(const fracdem::Block& b) {
  return std::unique_ptr<fracdem::Loading>(dynamic_cast<fracdem::Loading*>(b.plugin->descriptor->create(b.params)));
}

// One particle (mass 1) at the origin on a pin at (-1, 0), pulled by a constant
// force F: a pendulum of length 1 whose "gravity" is F. The force loading is
// listed after the pin on purpose: the pin reads the complete forces.
std::string pendulum(double dt, const std::string& F, const std::string& pin_extra) {
  return "fracdem: 1\n"
         "model: {type: square_lattice, nx: 1, ny: 1, spacing: 1.0, density: 1.0}\n"
         "integrator: {type: velocity_verlet, dt: " + num(dt) + "}\n"
         "loading:\n"
         "  - {type: pin, group: {all: true}, pin: [-1, 0]" + pin_extra + "}\n"
         "  - {type: force, group: {all: true}, F: " + F + "}\n"
         "stop: {max_steps: 1}\n";
}

// Complete elliptic integral of the first kind, K(k) = π / (2 agm(1, √(1 − k²))).
double ellipk(double k) {
  double a = 1, b = std::sqrt(1 - k * k);
  for (int i = 0; i < 40 && std::fabs(a - b) > 1e-17; ++i) {
    const double m = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = m;
  }
  return M_PI / (2 * a);
}

// Period of the pendulum: steps until `periods` periods have passed and returns
// twice the mean spacing of the crossings of the bottom (angle from the
// downward vertical = 0), linearly interpolated (the angular acceleration
// vanishes there, so the interpolation adds O(dt³)).
double pendulum_period(double dt, const std::string& extra, fracdem::Vec2 v, double periods_time) {
  auto b = build(pendulum(dt, "[0, -1]", extra));
  auto& w = b.world();
  const auto& P = w.particles;
  std::vector<double> cross;
  auto angle = [&] { return std::atan2(P.x[0] - (-1 + v.x * w.time), -(P.y[0] - v.y * w.time)); };
  b.sim->prepare();
  double u = angle(), t = w.time;
  while (w.time < periods_time) {
    b.sim->step();
    const double un = angle();
    if ((u > 0) != (un > 0)) cross.push_back(t + (w.time - t) * u / (u - un));
    u = un, t = w.time;
  }
  EXPECT_GE(cross.size(), 4u);
  if (cross.size() < 2) return std::nan("");  // no swing: every comparison fails
  return 2 * (cross.back() - cross.front()) / static_cast<double>(cross.size() - 1);
}

// A square lattice specimen (12 × 7 nodes, spacing 1, diagonals: shear-stiff
// central springs) hung on two pins at height y_pin, pulled apart along x.
const std::string kSprings = "model: {type: square_lattice, nx: 12, ny: 7, spacing: 1.0, density: 1.0, diagonals: true}\n"
                             "bonds: [{type: central_spring, k: 1.0}]\n";
// The same nodes joined by Timoshenko beams (rotational dofs: the members' moments count).
const std::string kBeams = "model: {type: square_lattice, nx: 12, ny: 7, spacing: 1.0, density: 1.0}\n"
                           "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.5}]\n";

std::string pinned_specimen(double y_pin, bool rotation, const std::string& qs, const std::string& integ = "",
                            const std::string& more = "", const std::string& lattice = kSprings) {
  const std::string r = rotation ? "true" : "false";
  return "fracdem: 1\n" + lattice +
         (integ.empty() ? std::string("integrator: {type: velocity_verlet, dt: 0.2}\n") : integ) +
         "loading:\n"
         "  - {type: pin, group: {x_below: 0.5}, pin: [-3, " + num(y_pin) + "], v: [-0.5, 0], damping: 0.3, rotation: " + r + "}\n"
         "  - {type: pin, group: {x_above: 10.5}, pin: [14, " + num(y_pin) + "], v: [0.5, 0], damping: 0.3, rotation: " + r + "}\n"
         "damping: {type: viscous, gamma: 0.3}\n" + more +
         (qs.empty() ? std::string("stop: {max_steps: 1}\n")
                     : "quasi_static: " + qs + "\nstop: {}\n");
}

struct PinReading {
  double moment = 0;  // about the pin's current position, of the forces on the members
  fracdem::Vec2 force{0, 0};
  double phi = 0;     // the group's rotation, from two of its members
};

// The state of the pin at column x0 = col, pin reference (px, py) moving at vx.
PinReading read_pin(fracdem::test::Built& b, double col, double px, double py, double vx) {
  const auto& P = b.world().particles;
  const double t = b.sim->load_clock();
  const double cx = px + vx * t, cy = py;
  PinReading r;
  std::size_t lo = P.n, hi = P.n;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (P.x0[p] != col) continue;
    r.moment += (P.x[p] - cx) * P.fy[p] - (P.y[p] - cy) * P.fx[p];
    if (P.has_rotations) r.moment += P.torque[p];
    r.force.x += P.fx[p], r.force.y += P.fy[p];
    if (lo == P.n || P.y0[p] < P.y0[lo]) lo = p;
    if (hi == P.n || P.y0[p] > P.y0[hi]) hi = p;
  }
  r.phi = std::atan2(-(P.x[hi] - P.x[lo]), P.y[hi] - P.y[lo]);
  return r;
}

}  // namespace

TEST(Pin, RigidLinksKeepTheBodyRigidWhileItTurns) {
  // Timoshenko beams (rotational dofs): the left column is the pin's body, the
  // right column is pulled down, so the body turns while the pin moves.
  // Every member distance and every distance to the pin stays the reference
  // one to rounding (coordinates ~10: 1e-12 leaves three orders of margin);
  // the members turn by the body's angle and move with v + ω × r.
  auto b = build("fracdem: 1\n"
                 "model: {type: square_lattice, nx: 4, ny: 4, spacing: 1.0, density: 1.0}\n"
                 "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.3}]\n"
                 "integrator: {type: velocity_verlet, dt: 0.1}\n"
                 "loading:\n"
                 "  - {type: pin, group: {x_below: 0.5}, pin: [-2, 1.5], v: [0.05, 0.02]}\n"
                 "  - {type: force, group: {x_above: 2.5}, F: [0, -0.05]}\n"
                 "stop: {max_steps: 1}\n");
  auto& w = b.world();
  const auto& P = w.particles;
  ASSERT_TRUE(P.has_rotations);
  std::vector<std::size_t> m;
  for (std::size_t p = 0; p < P.n; ++p)
    if (P.x0[p] < 0.5) m.push_back(p);
  ASSERT_EQ(m.size(), 4u);
  for (auto p : m) EXPECT_EQ(P.inv_mass_x[p] + P.inv_mass_y[p] + P.inv_inertia[p], 0.0);
  double worst_pair = 0, worst_pin = 0, worst_theta = 0, worst_v = 0, phi = 0;
  for (int s = 0; s < 400; ++s) {
    b.sim->step();
    const double px = -2 + 0.05 * w.time, py = 1.5 + 0.02 * w.time;
    phi = P.theta[m[0]] - P.theta0[m[0]];
    for (std::size_t a = 0; a < m.size(); ++a) {
      const auto i = m[a];
      const double d = std::hypot(P.x[i] - px, P.y[i] - py), d0 = std::hypot(P.x0[i] + 2, P.y0[i] - 1.5);
      worst_pin = std::max(worst_pin, std::fabs(d - d0));
      worst_theta = std::max(worst_theta, std::fabs(P.theta[i] - P.theta0[i] - phi));
      EXPECT_EQ(P.omega[i], P.omega[m[0]]);
      const double om = P.omega[i];
      worst_v = std::max(worst_v, std::fabs(P.vx[i] - (0.05 - om * (P.y[i] - py))));
      worst_v = std::max(worst_v, std::fabs(P.vy[i] - (0.02 + om * (P.x[i] - px))));
      // The angle of the member seen from the pin is its reference angle + φ.
      const double turn = std::atan2(P.y[i] - py, P.x[i] - px) - std::atan2(P.y0[i] - 1.5, P.x0[i] + 2);
      worst_theta = std::max(worst_theta, std::fabs(std::remainder(turn - phi, 2 * M_PI)));
      for (std::size_t c = a + 1; c < m.size(); ++c) {
        const auto j = m[c];
        const double e = std::hypot(P.x[i] - P.x[j], P.y[i] - P.y[j]) - std::hypot(P.x0[i] - P.x0[j], P.y0[i] - P.y0[j]);
        worst_pair = std::max(worst_pair, std::fabs(e));
      }
    }
  }
  EXPECT_GT(std::fabs(phi), 1e-3);  // it did turn
  EXPECT_LT(worst_pair, 1e-12);
  EXPECT_LT(worst_pin, 1e-12);
  EXPECT_LT(worst_theta, 1e-12);
  EXPECT_LT(worst_v, 1e-14);  // velocities ~0.1: rounding
}

TEST(Pin, PendulumPeriodMatchesTheEllipticIntegral) {
  // Released horizontally under F = [0, -1]: amplitude π/2 about the hanging
  // position, ω0² = F L / I = 1, exact period T = 4 K(sin(π/4)) / ω0 = 7.4163.
  // The scheme is second order: the error falls by ≈ 4 per halving of dt, and
  // at dt = 0.01 (ω0 dt = 0.01) it is below 2e-5 (leapfrog's harmonic phase
  // error alone is (ω0 dt)²/24 = 4e-6; the large swing reaches ω dt ≈ 0.014).
  const double T = 4 * ellipk(std::sin(M_PI / 4));
  double err[3];
  const double dts[3] = {0.04, 0.02, 0.01};
  for (int k = 0; k < 3; ++k) {
    err[k] = std::fabs(pendulum_period(dts[k], ", v: [0, 0]", {0, 0}, 3.3 * T) / T - 1);
    std::printf("pendulum dt %.3f: period error %.3e\n", dts[k], err[k]);
  }
  EXPECT_LT(err[2], 2e-5);
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.5);
  EXPECT_NEAR(err[1] / err[2], 4.0, 0.5);
  // A moving pin (a Galilean frame: the same period) and an extra inertia 1:
  // I = 2, ω0 = 1/√2, the period √2 T.
  const double Ti = std::sqrt(2.0) * T;
  const double e = std::fabs(pendulum_period(0.01, ", v: [0.2, -0.1], inertia: 1.0", {0.2, -0.1}, 3.3 * Ti) / Ti - 1);
  std::printf("pendulum with moving pin and inertia 1: period error %.3e\n", e);
  EXPECT_LT(e, 2e-5);
}

TEST(Pin, DampingDecaysSmallOscillationsAtTheSchemeRate) {
  // F = [1, 1e-3]: the equilibrium angle is atan(1e-3) and the start (φ = 0) is
  // 1e-3 from it, so the motion is linear to 1e-6. ω0 = 1, c = 0.1. After the
  // first (half) kick every step multiplies the amplitude by √(1 − c dt) (the
  // determinant of the step's map is 1 − c dt): the amplitude of the sampled
  // motion decays as exp(t ln(1 − c dt) / (2 dt)). Its peaks, interpolated by
  // parabolas through three samples (error O((ω0 dt)⁴)), follow that rate to
  // 1e-4 of the logarithm; the continuous exp(−c t/2) differs from it by
  // c dt / 2 = 5e-4 of the logarithm (the scheme's first-order damping).
  const double dt = 0.01, c = 0.1, eq = std::atan(1e-3);
  auto b = build(pendulum(dt, "[1, 1e-3]", ", v: [0, 0], damping: " + num(c)));
  auto& w = b.world();
  const auto& P = w.particles;
  std::vector<double> d, t;
  b.sim->prepare();
  while (w.time < 40) {
    b.sim->step();
    d.push_back(std::atan2(P.y[0], P.x[0] + 1) - eq);
    t.push_back(w.time);
  }
  std::vector<double> peak, when;
  for (std::size_t k = 1; k + 1 < d.size(); ++k)
    if (d[k] > d[k - 1] && d[k] >= d[k + 1]) {
      const double den = d[k + 1] - 2 * d[k] + d[k - 1];
      const double s = 0.5 * (d[k - 1] - d[k + 1]) / den;  // offset of the vertex in steps
      peak.push_back(d[k] - 0.25 * (d[k + 1] - d[k - 1]) * s);
      when.push_back(t[k] + s * dt);
    }
  ASSERT_GE(peak.size(), 5u);
  const double span = when.back() - when.front(), measured = std::log(peak.back() / peak.front());
  const double scheme = span * std::log(1 - c * dt) / (2 * dt), continuous = -c * span / 2;
  std::printf("damped decay over %.2f: log ratio %.8f, scheme %.8f, continuous %.8f\n", span, measured, scheme,
              continuous);
  EXPECT_NEAR(measured, scheme, 1e-4 * std::fabs(scheme));
  EXPECT_NEAR(measured, continuous, 1e-3 * std::fabs(continuous));
}

TEST(Pin, ApplyIsIdempotentWithinAStep) {
  // A pin driven by hand: prepare, the quasi-static probe at τ = 1 and 0, an
  // affine increment and a redone (rejected) step all call apply() at one step.
  auto b = build("fracdem: 1\n"
                 "model: {type: square_lattice, nx: 3, ny: 1, spacing: 1.0, density: 2.0}\n"
                 "integrator: {type: velocity_verlet, dt: 0.1}\n"
                 "loading: [{type: pin, group: {all: true}, pin: [1, -2], v: [0.3, 0.1], inertia: 0.5}]\n"
                 "stop: {max_steps: 1}\n");
  fracdem::World w = b.world();
  auto& P = w.particles;
  auto pin = instance(b.scene->loading()[0]);
  pin->init(w);
  w.dt = 0.1;
  pin->apply(w, 0.0);  // step 0: no advance
  for (std::size_t p = 0; p < P.n; ++p) {
    EXPECT_EQ(P.x[p], P.x0[p]);
    EXPECT_EQ(P.y[p], P.y0[p]);
  }
  // Forces on the members: M = Σ (x − P) f_y − (y − P_y) f_x about the pin (1, -2).
  const double fx[3] = {0.2, -0.1, 0.4}, fy[3] = {1.0, 0.5, -0.3};
  double M = 0, I = 0.5;
  for (std::size_t p = 0; p < 3; ++p) {
    P.fx[p] = fx[p], P.fy[p] = fy[p];
    M += (P.x0[p] - 1) * fy[p] - (P.y0[p] + 2) * fx[p];
    I += P.mass[p] * ((P.x0[p] - 1) * (P.x0[p] - 1) + (P.y0[p] + 2) * (P.y0[p] + 2));
  }
  ++w.step, w.time += w.dt;
  pin->apply(w, w.time);
  // The first kick is a half one: ω = dt/2 M/I, φ = dt ω.
  const double om = 0.5 * w.dt * M / I, phi = w.dt * om;
  auto angle = [&](std::size_t p, double t) {
    return std::atan2(P.y[p] - (-2 + 0.1 * t), P.x[p] - (1 + 0.3 * t)) - std::atan2(P.y0[p] + 2, P.x0[p] - 1);
  };
  for (std::size_t p = 0; p < 3; ++p) EXPECT_NEAR(angle(p, w.time), phi, 1e-15);
  EXPECT_NEAR(P.vy[0], 0.1 + om * (P.x[0] - (1 + 0.3 * w.time)), 1e-16);
  const auto x1 = P.x, y1 = P.y, vx1 = P.vx, vy1 = P.vy;
  // The probe and an affine increment at the same step: positions at the time
  // asked for, from the same angle, and back exactly.
  P.fx.assign(P.n, 5.0);  // whatever the slots hold now is not read again this step
  pin->apply(w, 1.0);
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_NEAR(P.x[p] - x1[p], 0.3 * (1.0 - w.time), 1e-15);
    EXPECT_NEAR(angle(p, 1.0), phi, 1e-15);
  }
  pin->apply(w, 0.0);
  pin->apply(w, w.time);
  EXPECT_EQ(P.x, x1);
  EXPECT_EQ(P.y, y1);
  EXPECT_EQ(P.vx, vx1);
  EXPECT_EQ(P.vy, vy1);
  // A rejected step: the kernel restores the clock and redoes the step with a
  // smaller dt; the advance is redone from the state before it, with the moment
  // of the first try. It equals a fresh pin that took the smaller step at once.
  w.time -= w.dt;
  w.dt = 0.04;
  w.time += w.dt;
  pin->apply(w, w.time);
  fracdem::World w2 = b.world();
  auto fresh = instance(b.scene->loading()[0]);
  fresh->init(w2);
  w2.dt = 0.04;
  fresh->apply(w2, 0.0);
  for (std::size_t p = 0; p < 3; ++p) w2.particles.fx[p] = fx[p], w2.particles.fy[p] = fy[p];
  ++w2.step, w2.time += w2.dt;
  fresh->apply(w2, w2.time);
  EXPECT_EQ(P.x, w2.particles.x);
  EXPECT_EQ(P.y, w2.particles.y);
  EXPECT_EQ(P.vx, w2.particles.vx);
  // The next step reads the slots again (a full kick now).
  ++w.step, w.time += w.dt;
  pin->apply(w, w.time);
  EXPECT_NE(P.x, w2.particles.x);
}

TEST(Pin, EccentricPinsTurnTheSpecimenIntoMomentBalance) {
  // Pins 2 above the axis of a symmetric specimen (y = 0..6, axis y = 3),
  // pulled apart quasi-statically. Free to turn, the specimen rotates until each
  // pin carries no moment: the force passes through both pins, horizontally.
  // Clamped (rotation: false), the specimen stays straight, the force runs along
  // its axis and each pin carries the moment F e, e = 2.
  const std::string qs = "{strain_step: 1.0e-4, max_strain: 3.0e-4, kinetic_energy_ratio: 1.0e-16, "
                         "max_relax_steps: 400000}";
  auto free = build(pinned_specimen(5.0, true, qs));
  auto clamp = build(pinned_specimen(5.0, false, qs));
  const auto rf = fracdem::test::run_quiet(free), rc = fracdem::test::run_quiet(clamp);
  ASSERT_EQ(rf.status, fracdem::RunStatus::Completed) << rf.stop_reason;
  ASSERT_EQ(rc.status, fracdem::RunStatus::Completed) << rc.stop_reason;
  EXPECT_EQ(rf.stop_reason, "max_strain reached");
  const auto o = free.sim->observe();
  EXPECT_EQ(o.get("relaxed"), 1.0);
  EXPECT_EQ(clamp.sim->observe().get("relaxed"), 1.0);
  const PinReading l = read_pin(free, 0.0, -3, 5, -0.5), r = read_pin(free, 11.0, 14, 5, 0.5);
  const PinReading lc = read_pin(clamp, 0.0, -3, 5, -0.5), rc_ = read_pin(clamp, 11.0, 14, 5, 0.5);
  const double e = 2.0;
  std::printf("free: F = (%.6e, %.3e), M/(F e) = %.3e, %.3e, phi = %.6e, %.6e\n", r.force.x, r.force.y,
              l.moment / (std::fabs(l.force.x) * e), r.moment / (std::fabs(r.force.x) * e), l.phi, r.phi);
  std::printf("clamp: F = %.6e, M/(F e) = %.6f, %.6f, phi = %.1e\n", rc_.force.x, lc.moment / (std::fabs(lc.force.x) * e),
              rc_.moment / (std::fabs(rc_.force.x) * e), lc.phi);
  ASSERT_GT(std::fabs(r.force.x), 0.0);
  // Relaxed to E_kin <= 1e-16 E_pot, the moment left is ~4e-9 of F e: 1e-6 is the bound.
  EXPECT_LT(std::fabs(l.moment), 1e-6 * std::fabs(l.force.x) * e);
  EXPECT_LT(std::fabs(r.moment), 1e-6 * std::fabs(r.force.x) * e);
  // Two-force member: equal and opposite forces along the line of the pins.
  EXPECT_NEAR(l.force.x, -r.force.x, 1e-5 * std::fabs(r.force.x));
  EXPECT_LT(std::fabs(r.force.y), 1e-5 * std::fabs(r.force.x));
  // The kernel's load is what the right pin transmits (the material pulls it back).
  EXPECT_NEAR(o.get("load"), -r.force.x, 1e-12 * std::fabs(r.force.x));
  // It turned, the two ends in mirror image (the specimen's mirror symmetry about x = 5.5).
  EXPECT_GT(std::fabs(l.phi), 1e-6);
  EXPECT_NEAR(l.phi, -r.phi, 1e-3 * std::fabs(l.phi));
  // Clamped: the force on the axis, 2 below the pins: M = ± F e to 1 %.
  EXPECT_EQ(lc.phi, 0.0);
  EXPECT_NEAR(std::fabs(lc.moment), std::fabs(lc.force.x) * e, 0.01 * std::fabs(lc.force.x) * e);
  EXPECT_NEAR(std::fabs(rc_.moment), std::fabs(rc_.force.x) * e, 0.01 * std::fabs(rc_.force.x) * e);
}

TEST(Pin, EveryIntegratorReachesTheSameBalance) {
  // The rotation is the pin's own, the free particles the integrator's: Verlet,
  // leapfrog, fixed and adaptive (step-rejecting) gear5 relax the eccentric
  // specimen to the same state. Each relaxed to E_kin <= 1e-16 E_pot: the
  // recorded loads agree to ~1e-9; 1e-7 is the bound.
  const std::string qs = "{strain_step: 1.0e-4, max_strain: 2.0e-4, kinetic_energy_ratio: 1.0e-16, "
                         "max_relax_steps: 400000}";
  const std::vector<std::string> integrators = {
      "integrator: {type: velocity_verlet, dt: 0.2}\n", "integrator: {type: leapfrog, dt: 0.2}\n",
      "integrator: {type: gear5, dt: 0.05}\n",
      "integrator: {type: gear5, dt: 0.05, tolerance: 1.0e-9, dt_min: 1.0e-4, dt_max: 0.1}\n"};
  std::vector<double> load, phi;
  for (const auto& integ : integrators) {
    auto b = build(pinned_specimen(5.0, true, qs, integ));
    const auto r = fracdem::test::run_quiet(b);
    ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
    EXPECT_EQ(b.sim->observe().get("relaxed"), 1.0) << integ;
    const PinReading l = read_pin(b, 0.0, -3, 5, -0.5);
    EXPECT_LT(std::fabs(l.moment), 1e-6 * std::fabs(l.force.x) * 2) << integ;
    load.push_back(b.sim->observe().get("load"));
    phi.push_back(l.phi);
    std::printf("%s  load %.12e, phi %.12e, %lld steps, %lld rejected\n", integ.c_str(), load.back(), phi.back(),
                static_cast<long long>(b.world().step), static_cast<long long>(b.sim->rejected_steps()));
  }
  for (std::size_t k = 1; k < load.size(); ++k) {
    EXPECT_NEAR(load[k], load[0], 1e-7 * std::fabs(load[0])) << integrators[k];
    EXPECT_NEAR(phi[k], phi[0], 1e-7 * std::fabs(phi[0])) << integrators[k];
  }
}

TEST(Pin, BeamSpecimenBalancesTheMomentsOfItsMembersToo) {
  // Timoshenko beams weld the members: each carries a moment τ_k, part of the
  // moment about the pin. At rest the total Σ r × f + τ vanishes while τ alone
  // does not (so a pin that ignored τ would stop elsewhere, with Σ r × f ≠ 0).
  const std::string qs = "{strain_step: 1.0e-4, max_strain: 2.0e-4, kinetic_energy_ratio: 1.0e-16, "
                         "max_relax_steps: 400000}";
  auto b = build(pinned_specimen(5.0, true, qs, "", "", kBeams));
  const auto r = fracdem::test::run_quiet(b);
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  ASSERT_TRUE(b.world().particles.has_rotations);
  EXPECT_EQ(b.sim->observe().get("relaxed"), 1.0);
  const auto& P = b.world().particles;
  double tau = 0;
  for (std::size_t p = 0; p < P.n; ++p)
    if (P.x0[p] < 0.5) tau += P.torque[p];
  const PinReading l = read_pin(b, 0.0, -3, 5, -0.5);
  const double Fe = std::fabs(l.force.x) * 2;
  std::printf("beams: M/(F e) = %.3e with the members' moments %.3e of F e, phi = %.6e\n", l.moment / Fe, tau / Fe, l.phi);
  EXPECT_LT(std::fabs(l.moment), 1e-6 * Fe);
  EXPECT_GT(std::fabs(tau), 1e-3 * Fe);
  EXPECT_GT(std::fabs(l.phi), 1e-6);
}

TEST(Pin, HingedJointsLeaveTheMembersRotationsFree) {
  // joints: hinged: the members turn on their own (their θ is not the body's φ) and,
  // at rest, carry no moment (τ_k = 0 where their rotation is free), so the forces
  // alone balance about the pin.
  const std::string qs = "{strain_step: 1.0e-4, max_strain: 2.0e-4, kinetic_energy_ratio: 1.0e-16, "
                         "max_relax_steps: 400000}";
  std::string text = pinned_specimen(5.0, true, qs, "", "", kBeams);
  for (std::size_t at = text.find("rotation: true"); at != std::string::npos; at = text.find("rotation: true", at + 1))
    text.replace(at, 14, "rotation: true, joints: hinged");
  auto b = build(text);
  const auto r = fracdem::test::run_quiet(b);
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  EXPECT_EQ(b.sim->observe().get("relaxed"), 1.0);
  const auto& P = b.world().particles;
  const PinReading l = read_pin(b, 0.0, -3, 5, -0.5);
  const double Fe = std::fabs(l.force.x) * 2;
  double tau = 0, spread = 0;
  for (std::size_t p = 0; p < P.n; ++p)
    if (P.x0[p] < 0.5) {
      tau = std::max(tau, std::fabs(P.torque[p]));
      spread = std::max(spread, std::fabs(P.theta[p] - P.theta0[p] - l.phi));
      ASSERT_NE(P.inv_inertia[p], 0.0);  // free
    }
  std::printf("hinged: M/(F e) = %.3e, max |tau| %.3e of F e, max |theta - phi| = %.3e, phi = %.3e\n", l.moment / Fe,
              tau / Fe, spread, l.phi);
  EXPECT_LT(std::fabs(l.moment), 1e-6 * Fe);  // read_pin adds τ: ~0 here
  EXPECT_LT(tau, 1e-6 * Fe);
  EXPECT_GT(spread, 1e-3 * std::fabs(l.phi));  // not welded to the body
  EXPECT_GT(std::fabs(l.phi), 1e-6);
}

TEST(Pin, PinsOnTheAxisOfASymmetricSpecimenDoNotTurnIt) {
  // The same specimen with the pins on its axis (y = 3): by symmetry no moment,
  // no rotation. |φ| stays at rounding, far below the eccentric case's ~1e-4,
  // and the measured strain is the pins' stretch exactly (no rotation adds to
  // the members' mean displacement).
  const std::string qs = "{strain_step: 1.0e-4, max_strain: 3.0e-4, kinetic_energy_ratio: 1.0e-16, "
                         "max_relax_steps: 400000}";
  auto b = build(pinned_specimen(3.0, true, qs, "", "output: [{type: csv, every: 1}]\n"));
  const fs::path dir = fs::temp_directory_path() / ("fracdem_pin_axis_" + std::to_string(::getpid()));
  const auto r = fracdem::test::run_quiet(b, dir.string());
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  const auto t = fracdem::test::read_csv((dir / "observables.csv").string());
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(t["strain"][k], 1.0e-4 * k, 1e-13);
    EXPECT_EQ(t["relaxed"][k], 1.0);
  }
  const PinReading l = read_pin(b, 0.0, -3, 3, -0.5), rr = read_pin(b, 11.0, 14, 3, 0.5);
  std::printf("on axis: phi = %.3e, %.3e, M/(F d) = %.3e\n", l.phi, rr.phi, l.moment / (std::fabs(l.force.x) * 3));
  EXPECT_LT(std::fabs(l.phi), 1e-12);
  EXPECT_LT(std::fabs(rr.phi), 1e-12);
  EXPECT_GT(t["stress"].back(), 0.0);
  fs::remove_all(dir);
}

TEST(Pin, QuasiStaticProbeLeavesTheStateUnchanged) {
  // setup_quasi_static probes the strain rate by putting the loadings at τ = 1
  // and back at 0 before the first step. Afterwards the members sit exactly at
  // their reference (φ = 0 gives x0 + v τ with nothing added), moving at the
  // pin's velocity, and the probe found the rate (v_R − v_L) / gauge = 1/11.
  // Prepared, the state is the one of the same scene without the driver but
  // for the velocities of the members, which the driver holds at rest.
  const std::string qs = "{strain_step: 1.0e-4, max_strain: 1.0e-4}";
  auto q = build(pinned_specimen(5.0, true, qs));
  auto d = build(pinned_specimen(5.0, true, ""));
  const auto &Q = q.world().particles, &D = d.world().particles;
  EXPECT_EQ(Q.x, Q.x0);
  EXPECT_EQ(Q.y, Q.y0);
  for (std::size_t p = 0; p < Q.n; ++p) {
    if (Q.x0[p] < 0.5) { EXPECT_EQ(Q.vx[p], -0.5); }
    if (Q.x0[p] > 10.5) { EXPECT_EQ(Q.vx[p], 0.5); }
    EXPECT_EQ(Q.vy[p], 0.0);
  }
  const std::string pipeline = q.sim->describe_pipeline();
  EXPECT_NE(pipeline.find("(load time 0.0011 per step)"), std::string::npos) << pipeline;  // 1e-4 / (1/11)
  q.sim->prepare();
  d.sim->prepare();
  EXPECT_EQ(Q.x, D.x);
  EXPECT_EQ(Q.y, D.y);
  EXPECT_EQ(Q.fx, D.fx);
  EXPECT_EQ(Q.fy, D.fy);
  for (std::size_t p = 0; p < Q.n; ++p) {
    const bool member = Q.x0[p] < 0.5 || Q.x0[p] > 10.5;
    EXPECT_EQ(Q.vx[p], 0.0);
    EXPECT_EQ(D.vx[p], member ? (Q.x0[p] < 0.5 ? -0.5 : 0.5) : 0.0);
  }
}

TEST(Pin, AffineIncrementsReachTheSameBalance) {
  // The driver's affine increments call apply() again between steps: the
  // rotation must not advance there. Both runs end in the same equilibrium
  // (to the relaxation tolerance).
  const std::string qs = "{strain_step: 1.0e-4, max_strain: 2.0e-4, kinetic_energy_ratio: 1.0e-16, "
                         "max_relax_steps: 400000";
  auto a = build(pinned_specimen(5.0, true, qs + ", affine: true}"));
  auto p = build(pinned_specimen(5.0, true, qs + "}"));
  ASSERT_EQ(fracdem::test::run_quiet(a).status, fracdem::RunStatus::Completed);
  ASSERT_EQ(fracdem::test::run_quiet(p).status, fracdem::RunStatus::Completed);
  const PinReading la = read_pin(a, 0.0, -3, 5, -0.5), lp = read_pin(p, 0.0, -3, 5, -0.5);
  std::printf("affine: phi %.9e vs %.9e, steps %lld vs %lld\n", la.phi, lp.phi,
              static_cast<long long>(a.world().step), static_cast<long long>(p.world().step));
  EXPECT_NEAR(la.phi, lp.phi, 1e-5 * std::fabs(lp.phi));
  EXPECT_NEAR(la.force.x, lp.force.x, 1e-5 * std::fabs(lp.force.x));
  EXPECT_LT(std::fabs(la.moment), 1e-5 * std::fabs(la.force.x) * 2);
}

TEST(Pin, BadInputIsReported) {
  const std::string head = "fracdem: 1\n"
                           "model: {type: square_lattice, nx: 3, ny: 2, spacing: 1.0, density: 1.0}\n"
                           "bonds: [{type: central_spring, k: 1.0}]\n"
                           "integrator: {type: velocity_verlet, dt: 0.1}\n";
  const std::string tail = "stop: {max_steps: 1}\n";
  // A group that selects nothing.
  std::string e = build_error(head + "loading: [{type: pin, group: {x_above: 50}, pin: [-1, 0], v: [0, 0]}]\n" + tail);
  EXPECT_NE(e.find("loading[0].group: selects no particle"), std::string::npos) << e;
  // A pin on top of every member (one member here).
  e = build_error(head + "loading: [{type: pin, group: {x_below: 0.5, y_below: 0.5}, pin: [0, 0], v: [0, 0]}]\n" + tail);
  EXPECT_NE(e.find("loading[0].pin: [0, 0] coincides with every particle of loading[0].group (1 selected)"),
            std::string::npos) << e;
  // Required parameters, types and ranges: the scene validation names them.
  e = build_error(head + "loading: [{type: pin, group: {x_below: 0.5}, v: [0, 0]}]\n" + tail);
  EXPECT_NE(e.find("loading[0]: missing required parameter 'pin' of loading plugin 'pin'"), std::string::npos) << e;
  e = build_error(head + "loading: [{type: pin, group: {x_below: 0.5}, pin: [-1, 0]}]\n" + tail);
  EXPECT_NE(e.find("loading[0]: missing required parameter 'v' of loading plugin 'pin'"), std::string::npos) << e;
  e = build_error(head + "loading: [{type: pin, group: {x_below: 0.5}, pin: [-1, 0], v: [0, 0], damping: -1}]\n" + tail);
  EXPECT_NE(e.find("loading[0].damping: value out of range"), std::string::npos) << e;
  e = build_error(head + "loading: [{type: pin, group: {x_below: 0.5}, pin: [-1, 0], v: [0, 0], rotation: 3}]\n" + tail);
  EXPECT_NE(e.find("loading[0].rotation: expected true or false"), std::string::npos) << e;
  // Damping the explicit scheme cannot take: c dt = 25 × 0.1 >= 2.
  e = build_error(head + "loading: [{type: pin, group: {x_below: 0.5}, pin: [-1, 0], v: [0, 0], damping: 25}]\n" + tail);
  EXPECT_NE(e.find("loading[0].damping: c dt = 25 × 0.1 = 2.5 >= 2"), std::string::npos) << e;
  // rotation: false needs no damping limit (nothing turns), and a run works.
  EXPECT_EQ(build_error(head + "loading: [{type: pin, group: {x_below: 0.5}, pin: [-1, 0], v: [0, 0], damping: 25, "
                               "rotation: false}]\n" + tail), "");
}

TEST(Pin, DryRunListsThePin) {
  const fs::path dir = fs::temp_directory_path() / ("fracdem_pin_dry_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "pin.yaml") << pinned_specimen(5.0, true, "");
  int status;
  const std::string log =
      fracdem::test::run_command(fracdem::test::fracdem_binary() + " run " + (dir / "pin.yaml").string() + " --dry-run", status);
  EXPECT_EQ(status, 0) << log;
  EXPECT_NE(log.find("II.4 boundary conditions: pin, pin"), std::string::npos) << log;
  EXPECT_NE(log.find("strain: loading groups loading[0] and loading[1] along x, gauge length 11"), std::string::npos) << log;
  fs::remove_all(dir);
}
