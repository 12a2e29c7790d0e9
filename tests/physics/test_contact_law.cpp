// fracdem/contact_law.hpp (issue 20, "One contact path"): the contact mechanics
// that hertz_disk, polygon_overlap and the half_plane and segment walls share.
// The slip clamp of the tangential spring (sticking, sliding at the Coulomb
// limit, either sign, no division without stiffness), the damped normal force
// that never pulls, the friction cap; the energies against the integral of their
// forces; the two evaluation orders of the Hertz and overlap stiffnesses agree to
// rounding; and the walls use the same tangential spring as the pairs: a disk and
// a square held on a half-plane that slides underneath them load elastically with
// k_t v t, then slide at μ F_n.
//
// Tolerances: closed forms of a few operations hold to 1e-14 (a few ulp of
// values of order 10); the two evaluation orders of one formula differ by
// rounding only, 4e-15 relative; derivatives by central differences hold to
// the truncation and rounding stated at each; the walls' stick–slip to 1e-9
// relative, since the overlap is held constant (test_hertz.cpp's pair needs
// 1e-3 while sticking because its centre line turns).

#include <cmath>

#include "fracdem/contact_law.hpp"
#include "fracdem/polygon.hpp"
#include "harness.hpp"
#include "plugin_catalog.hpp"

namespace contact = fracdem::contact;
using fracdem::test::build;
using fracdem::test::num;

TEST(ContactLaw, SlipClampSticksThenHoldsTheCoulombLimit) {
  // Sticking: ξ grows by v_t Δt while k |ξ| ≤ μ F_n.
  EXPECT_DOUBLE_EQ(contact::advance_slip(0.1, 2.0, 0.01, 10.0, 5.0), 0.12);
  // Sliding: held at ± cap / k, the sign of the motion kept.
  EXPECT_DOUBLE_EQ(contact::advance_slip(0.45, 2.0, 0.1, 10.0, 5.0), 0.5);
  EXPECT_DOUBLE_EQ(contact::advance_slip(-0.45, -2.0, 0.1, 10.0, 5.0), -0.5);
  // No normal force (cap 0): the spring is released, whichever its sign.
  EXPECT_EQ(contact::advance_slip(0.3, 1.0, 0.1, 10.0, 0.0), 0.0);
  // No stiffness: k |ξ| > cap cannot hold, nothing is divided, ξ just grows.
  EXPECT_DOUBLE_EQ(contact::advance_slip(0.3, 1.0, 0.1, 0.0, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(contact::advance_slip(0.3, 1.0, 0.1, 0.0, 2.0), 0.4);
  // The k > 0 guard: only a negative cap with k = 0 passes the test k |ξ| > cap;
  // it releases the spring instead of dividing by zero.
  EXPECT_EQ(contact::advance_slip(0.3, 1.0, 0.1, 0.0, -1.0), 0.0);
}

TEST(ContactLaw, RespondDampsTheNormalForceNeverPullsAndCapsTheFriction) {
  const double meff = 2.0, nx = 0.6, ny = 0.8;
  contact::Law law{/*gamma_n=*/3.0, /*gamma_t=*/50.0, /*friction=*/true, /*spring=*/false, /*dt=*/0.0};
  double xi = 0;
  const auto none = [] { return 0.0; };
  // Approaching at v_n = −0.1 along n, no sliding: F_n = F_el + γ_n m_eff |v_n|.
  auto r = contact::respond(law, 0.5, 10.0, none, meff, nx, ny, -0.1 * nx, -0.1 * ny, xi);
  EXPECT_NEAR(r.normal, 10.0 + 3.0 * 2.0 * 0.1, 1e-14);
  EXPECT_NEAR(r.tangential, 0.0, 1e-15);
  EXPECT_NEAR(r.fx, r.normal * nx, 1e-14);
  EXPECT_NEAR(r.fy, r.normal * ny, 1e-14);
  // Separating fast: the damping would pull; the contact gives zero instead.
  r = contact::respond(law, 0.5, 10.0, none, meff, nx, ny, 5.0 * nx, 5.0 * ny, xi);
  EXPECT_EQ(r.normal, 0.0);
  EXPECT_EQ(r.tangential, 0.0);  // and no friction without a normal force
  // Sliding along t = (−n_y, n_x) at 1: viscous friction −γ_t m_eff v_t = −100,
  // capped at μ F_n = 5, against the motion.
  r = contact::respond(law, 0.5, 10.0, none, meff, nx, ny, -ny, nx, xi);
  EXPECT_NEAR(r.tangential, -5.0, 1e-14);
  EXPECT_NEAR(r.fx, 10.0 * nx + 5.0 * ny, 1e-13);
  // Slowly: below the cap, the viscous force itself.
  r = contact::respond(law, 0.5, 10.0, none, meff, nx, ny, -0.01 * ny, 0.01 * nx, xi);
  EXPECT_NEAR(r.tangential, -1.0, 1e-14);
  EXPECT_EQ(xi, 0.0);  // no spring: the history is not touched
  // With the spring: F_t = −k ξ − γ_t m_eff v_t after ξ ← ξ + v_t Δt; the
  // stiffness is asked for only then.
  law.spring = true;
  law.gamma_t = 0.0;
  law.dt = 0.1;
  int asked = 0;
  const auto k = [&] { ++asked; return 20.0; };
  xi = 0.01;
  r = contact::respond(law, 0.5, 10.0, k, meff, nx, ny, -0.1 * ny, 0.1 * nx, xi);
  EXPECT_NEAR(xi, 0.02, 1e-15);
  EXPECT_NEAR(r.tangential, -0.4, 1e-14);
  EXPECT_EQ(asked, 1);
  law.friction = false;  // μ = 0 in the law: no tangential force, no stiffness
  contact::respond(law, 0.0, 10.0, k, meff, nx, ny, 0.0, 1.0, xi);
  EXPECT_EQ(asked, 1);
}

TEST(ContactLaw, EnergiesAreTheIntegralsOfTheirForces) {
  // Hertz: d/dδ (8/15) E* √R* δ^(5/2) = (4/3) E* √R* δ^(3/2). Central
  // differences with h = 1e-7 δ: truncation (h/δ)² ≈ 1e-14, rounding 1e-16 δ/h = 1e-9.
  const double estar = 3.5e3, rstar = 0.3;
  for (double d : {1e-4, 1e-2, 0.1}) {
    const double h = 1e-7 * d;
    const double dU = (contact::hertz_energy(estar, rstar, d + h) - contact::hertz_energy(estar, rstar, d - h)) / (2 * h);
    const double f = contact::hertz_force(contact::hertz_prefactor(estar), rstar, d);
    EXPECT_NEAR(dU, f, 1e-8 * f) << d;
    EXPECT_NEAR(contact::hertz_contact(estar, rstar, d).force, f, 4e-15 * f);  // the walls' order
  }
  // Overlap law, parallel faces of width w: A = w δ, E A² / (2 L_c w) has the
  // derivative E w δ / L_c = E A / L_c (exact: a quadratic, h = 1e-3 δ).
  const double E = 1e4, lc = 0.7, w = 0.4;
  for (double d : {1e-3, 0.05}) {
    const double h = 1e-3 * d;
    const double dU = (contact::overlap_energy(E, w * (d + h), lc, w) - contact::overlap_energy(E, w * (d - h), lc, w)) /
                      (2 * h);
    EXPECT_NEAR(dU, contact::overlap_force(E, w * d, lc), 1e-9 * contact::overlap_force(E, w * d, lc));
  }
}

TEST(ContactLaw, TheTwoEvaluationOrdersOfOneStiffnessAgreeToRounding) {
  // Kept side by side so that the existing scenes keep their bits: the pairs
  // fold kt_ratio into the product, the walls multiply the normal stiffness.
  const double kt = 0.7, estar = 2.2e4, rstar = 0.35, E = 1.0e7, w = 3.1e-3, lc = 4.2e-3;
  for (double d : {1e-6, 1e-3, 0.05}) {
    const double pair = contact::hertz_tangential_stiffness(kt, contact::hertz_prefactor(estar), rstar, d);
    const double wall = kt * contact::hertz_contact(estar, rstar, d).stiffness;
    EXPECT_NEAR(pair, wall, 4e-15 * wall) << d;
  }
  EXPECT_NEAR(contact::overlap_tangential_stiffness(kt, E, w, lc), kt * contact::overlap_stiffness(E, w, lc),
              4e-15 * kt * contact::overlap_stiffness(E, w, lc));
  // Equivalent quantities.
  EXPECT_DOUBLE_EQ(contact::hertz_radius(0.5, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(contact::overlap_length(0.5, 0.5), 0.5);       // L_c = r for equal radii
  EXPECT_DOUBLE_EQ(contact::overlap_length_rigid(0.5), 1.0);      // the limit r_j → ∞
  EXPECT_DOUBLE_EQ(contact::equivalent_radius(M_PI * 0.09), 0.3);
  EXPECT_DOUBLE_EQ(contact::effective_mass(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(1.0 / contact::hertz_modulus(1.0, 0.0), 2.0);  // two half-spaces
  EXPECT_DOUBLE_EQ(contact::hertz_modulus_mixed(contact::hertz_compliance(1.0, 0.0), contact::hertz_compliance(1.0, 0.0)),
                   0.5);
}

namespace {

constexpr double kE = 1.0e4, kNu = 0.3, kR = 0.5;

// One disk (mass 1) clamped (x, y, rotation) with its lowest point d below the
// line y = −0.5 + ... of a half-plane that slides along x at speed v.
std::string clamped_on_sliding_floor(double d, double v, double mu, double kt_ratio, double dt) {
  return "fracdem: 1\n"
         "model: {type: square_lattice, nx: 1, ny: 1, spacing: 1.0, radius: " + num(kR) + ", density: 1.0}\n"
         "walls: [{type: half_plane, point: [0, " + num(-kR + d) + "], normal: [0, 1], E: " + num(kE) +
         ", nu: " + num(kNu) + ", mu: " + num(mu) + ", kt_ratio: " + num(kt_ratio) + ", velocity: [" + num(v) +
         ", 0]}]\n"
         "loading: [{type: velocity, group: {all: true}, v: [0, 0], dofs: xyt}]\n"
         "integrator: {type: velocity_verlet, dt: " + num(dt) + "}\n"
         "stop: {max_steps: 1}\n";
}

}  // namespace

TEST(ContactLaw, AWallsTangentialSpringIsThePairsLaw) {
  // The floor slides under the clamped disk at v: the disk is dragged along +x
  // by F_t = k_t v t, k_t = kt_ratio · 2 E* √(r δ) (E* = E/(1 − ν²), R* = r:
  // the rigid wall), until μ F_n; then F_t = μ F_n. The overlap is constant,
  // so the checks are tighter than the pair's (whose frame turns): 1e-9.
  const double d = 1e-3, v = 1e-4, dt = 1e-3, kt_ratio = 0.8, mu = 0.3;
  auto b = build(clamped_on_sliding_floor(d, v, mu, kt_ratio, dt));
  b.sim->prepare();
  const double estar = kE / (1 - kNu * kNu);
  const double fn = 4.0 / 3.0 * estar * std::sqrt(kR) * std::pow(d, 1.5);
  const double kt = kt_ratio * 2 * estar * std::sqrt(kR * d);
  const double t_slip = mu * fn / (kt * v);
  bool stuck = false, slid = false;
  for (int s = 1; s <= static_cast<int>(3 * t_slip / dt); ++s) {
    b.sim->step();
    const double t = b.world().time;
    const fracdem::Vec2 on_wall = b.sim->wall_force(0);  // the opposite of the force on the disk
    EXPECT_NEAR(-on_wall.y, fn, 1e-9 * fn);
    if (t < 0.9 * t_slip) {
      EXPECT_NEAR(-on_wall.x, kt * v * t, 1e-9 * kt * v * t) << "t = " << t;
      stuck = true;
    } else if (t > 1.1 * t_slip) {
      EXPECT_NEAR(-on_wall.x, mu * fn, 1e-9 * fn) << "t = " << t;
      slid = true;
    }
  }
  EXPECT_TRUE(stuck);
  EXPECT_TRUE(slid);
}

TEST(ContactLaw, APolygonOnAWallGetsTheOverlapLawsSpring) {
  // A unit square held 0.01 deep in a half-plane (L_c = 2 r_eq, w = 1) that
  // slides underneath: k_t = kt_ratio · E w / L_c, F_n = E A / L_c.
  fracdem::PluginCatalog catalog;
  fracdem::Params p("walls[0] (half_plane)");
  const double v = 0.05, dt = 1e-3, kt_ratio = 0.5, mu = 0.4;
  p.set("point", fracdem::Vec2{0, -0.49});
  p.set("normal", fracdem::Vec2{0, 1});
  p.set("velocity", fracdem::Vec2{v, 0});
  p.set("E", kE);
  p.set("nu", kNu);
  p.set("gamma_n", 0.0);
  p.set("mu", mu);
  p.set("gamma_t", 0.0);
  p.set("kt_ratio", kt_ratio);
  std::unique_ptr<fracdem::Wall> wall(dynamic_cast<fracdem::Wall*>(catalog.get("wall", "half_plane").descriptor->create(p)));
  fracdem::World world;
  auto& P = world.particles;
  P.has_polygons = P.has_rotations = true;
  P.resize(1);
  fracdem::set_polygon(P, 0, {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}, 1.0);
  wall->init(world);
  const double lc = 2 * std::sqrt(1 / M_PI), fn = kE * 0.01 / lc, kt = kt_ratio * kE * 1.0 / lc;
  world.contacts.dt = dt;
  bool stuck = false, slid = false;
  for (int s = 1; s <= 400; ++s) {
    const double t = s * dt;
    // The wall moves along its own line, so the overlap stays; its position is p0 + v t.
    P.fx[0] = P.fy[0] = P.torque[0] = 0;
    wall->add_forces(world, t);
    EXPECT_NEAR(P.fy[0], fn, 1e-9 * fn);
    if (kt * v * t < 0.9 * mu * fn) {
      EXPECT_NEAR(P.fx[0], kt * v * t, 1e-9 * kt * v * t) << "t = " << t;  // dragged along +x
      stuck = true;
    } else if (kt * v * t > 1.1 * mu * fn) {
      EXPECT_NEAR(P.fx[0], mu * fn, 1e-9 * fn) << "t = " << t;
      slid = true;
    }
  }
  EXPECT_TRUE(stuck);
  EXPECT_TRUE(slid);
}
