// Hertz contact of disks, Wittel et al. Eq. 4 / docs/physics.md "Hertz contact of disks":
// the force law, a head-on collision (restitution, largest overlap and contact
// duration against the analytic Hertz values), damping, friction balance, bonds
// that shield contacts, and the tangential spring (static friction): elastic
// loading k_t v t, sliding at μ F_n, history forgotten when the pair opens.

#include <cmath>
#include <random>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

namespace {


constexpr double kE = 1.0e4, kNu = 0.3, kR = 0.5;
const double kEstar = kE / (2 * (1 - kNu * kNu));  // same material on both sides
const double kDensity = 1.0 / (M_PI * kR * kR);    // mass 1
// ∫₀¹ dx / √(1 − x^(5/2)) = √π Γ(7/5) / Γ(9/10): the Hertz contact duration is
// 2 · this · δ_max / v0.
const double kHertzDuration = std::sqrt(M_PI) * std::tgamma(1.4) / std::tgamma(0.9);

// Two loose disks of radius 0.5 on the x axis, `spacing` apart.
std::string pair(double spacing, const std::string& contact, const std::string& extra) {
  return "fracdem: 1\n"
         "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: " + num(spacing) + ", radius: " + num(kR) +
         ", density: " + num(kDensity) + "}\n"
         "contacts: [{type: hertz_disk, E: " + num(kE) + ", nu: " + num(kNu) + contact + "}]\n" + extra;
}

}  // namespace

TEST(Hertz, ForceLawIsFourThirdsEStarRootRDeltaToTheThreeHalves) {
  auto b = build(pair(1.0, "", "integrator: {type: velocity_verlet, dt: 1e-4}\nstop: {max_steps: 1}\n"));
  auto& P = b.world().particles;
  for (double d : {1e-4, 1e-3, 0.01}) {
    P.x[1] = P.x[0] + 2 * kR - d;
    b.sim->update_neighbors(true);
    b.sim->compute_forces();
    const double expected = 4.0 / 3.0 * kEstar * std::sqrt(kR / 2) * std::pow(d, 1.5);
    EXPECT_NEAR(P.fx[1], expected, 1e-12 * expected) << "overlap " << d;  // repulsive: j pushed to +x
    EXPECT_NEAR(P.fx[0], -expected, 1e-12 * expected);
    EXPECT_NEAR(b.sim->potential_energy(), 8.0 / 15.0 * kEstar * std::sqrt(kR / 2) * std::pow(d, 2.5),
                1e-12 * expected * d);
  }
  P.x[1] = P.x[0] + 2 * kR + 1e-3;  // apart: nothing
  b.sim->compute_forces();
  EXPECT_EQ(P.fx[1], 0.0);
}

namespace {

struct Collision {
  double restitution, max_overlap, duration;
};

// Head-on collision at relative speed 2 v, no damping unless gamma_n > 0.
Collision collide(double v, double dt, double gamma_n) {
  const std::string extra =
      "integrator: {type: velocity_verlet, dt: " + num(dt) + "}\n"
      "loading:\n"
      "  - {type: initial_velocity, group: {x_below: 0.1}, v: [" + num(v) + ", 0]}\n"
      "  - {type: initial_velocity, group: {x_above: 0.9}, v: [" + num(-v) + ", 0]}\n"
      "stop: {max_steps: 1}\n";
  auto b = build(pair(1.0 + 2 * v * 0.01, ", gamma_n: " + num(gamma_n), extra));  // touch after 0.01
  auto& P = b.world().particles;
  b.sim->prepare();
  double max_overlap = 0, t_in = -1, t_out = -1;
  for (long s = 0; s < 10000000; ++s) {
    b.sim->step();
    const double d = 2 * kR - (P.x[1] - P.x[0]);
    max_overlap = std::max(max_overlap, d);
    if (d > 0 && t_in < 0) t_in = b.world().time;
    if (d <= 0 && t_in >= 0) {
      t_out = b.world().time;
      break;
    }
  }
  // Restitution: separation speed after over approach speed before (both 2v at e = 1).
  return {(P.vx[1] - P.vx[0]) / (2 * v), max_overlap, t_out - t_in};
}

}  // namespace

TEST(Hertz, HeadOnCollisionReturnsTheImpactSpeedWithHertzDurationAndOverlap) {
  const double v = 0.1, v0 = 2 * v, meff = 0.5;
  const double K = 4.0 / 3.0 * kEstar * std::sqrt(kR / 2);
  // Energy balance ½ m_eff v0² = (2/5) K δ_max^(5/2); duration 2 ∫ dδ / v(δ) = 2.94328 δ_max / v0.
  const double dmax = std::pow(5 * meff * v0 * v0 / (4 * K), 0.4);
  const double tc = 2 * kHertzDuration * dmax / v0;
  const auto c = collide(v, tc / 4000, 0.0);
  std::printf("restitution %.9f, max overlap %.6g (Hertz %.6g), duration %.6g (Hertz %.6g)\n", c.restitution,
              c.max_overlap, dmax, c.duration, tc);
  // Verlet conserves the energy of the pair up to O((ωΔt)²) while in contact and returns it exactly
  // when the force is back to zero; with Δt = t_c/4000 the restitution is 1 within 1e-6.
  EXPECT_NEAR(c.restitution, 1.0, 1e-6);
  EXPECT_NEAR(c.max_overlap, dmax, 1e-3 * dmax);
  EXPECT_NEAR(c.duration, tc, 2e-3 * tc);  // the duration is resolved to one step, t_c/4000 at each end
}

TEST(Hertz, RestitutionFallsMonotonicallyWithNormalDamping) {
  const double v = 0.1;
  const double K = 4.0 / 3.0 * kEstar * std::sqrt(kR / 2);
  const double tc = 2 * kHertzDuration * std::pow(5 * 0.5 * 0.04 / (4 * K), 0.4) / 0.2;
  double previous = 1.0;
  for (double g : {5.0, 20.0, 50.0, 100.0}) {
    const double e = collide(v, tc / 2000, g).restitution;
    EXPECT_LT(e, previous) << "gamma_n " << g;
    EXPECT_GT(e, 0.0);
    previous = e;
  }
  EXPECT_LT(previous, 0.9);  // the damping is strong enough to matter
}

TEST(Hertz, FrictionKeepsForcesAndMomentsBalanced) {
  // A cluster of overlapping disks with random velocities and spins: the sum of all
  // forces and of all moments about the origin (spin moments plus x × F) vanishes.
  auto b = build(
      "fracdem: 1\n"
      "model: {type: triangular_lattice, nx: 6, ny: 5, spacing: 0.95, radius: 0.5, density: 1.0}\n"
      "contacts: [{type: hertz_disk, E: 1000, nu: 0.25, gamma_n: 3, mu: 0.5, gamma_t: 50}]\n"
      "integrator: {type: velocity_verlet, dt: 1e-4}\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  ASSERT_TRUE(P.has_rotations);  // friction needs them
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t p = 0; p < P.n; ++p) {
    P.x[p] += 0.02 * u(rng), P.y[p] += 0.02 * u(rng);
    P.vx[p] = u(rng), P.vy[p] = u(rng), P.omega[p] = 5 * u(rng);
  }
  b.sim->update_neighbors(true);
  b.sim->compute_forces();
  double sx = 0, sy = 0, mz = 0, scale = 0, capped = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    sx += P.fx[p], sy += P.fy[p];
    mz += P.torque[p] + P.x[p] * P.fy[p] - P.y[p] * P.fx[p];
    scale += std::fabs(P.fx[p]) + std::fabs(P.fy[p]) + std::fabs(P.torque[p]);
  }
  const auto& t = b.world().contacts;
  for (std::size_t c = 0; c < t.size(); ++c) {
    // |F_t| ≤ μ F_n: the tangential part of the pair force.
    const double dx = P.x[t.j[c]] - P.x[t.i[c]], dy = P.y[t.j[c]] - P.y[t.i[c]];
    const double l = std::hypot(dx, dy);
    const double ft = (-t.fxi[c] * -dy + -t.fyi[c] * dx) / l;
    EXPECT_LE(std::fabs(ft), 0.5 * t.normal_force[c] * (1 + 1e-12) + 1e-300) << "pair " << c;
    if (std::fabs(ft) > 0.499 * t.normal_force[c] && t.normal_force[c] > 0) ++capped;
  }
  ASSERT_GT(scale, 1.0);
  EXPECT_GT(capped, 0) << "some contacts slide (friction at the Coulomb cap)";
  EXPECT_NEAR(sx, 0.0, 1e-12 * scale);
  EXPECT_NEAR(sy, 0.0, 1e-12 * scale);
  EXPECT_NEAR(mz, 0.0, 1e-11 * scale);
}

TEST(Hertz, AnIntactBondShieldsItsPairUntilItBreaks) {
  auto b = build(
      "fracdem: 1\n"
      "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: 1.0, radius: 0.5, density: 1.0}\n"
      "bonds: [{type: central_spring, k: 10.0}]\n"
      "contacts: [{type: hertz_disk, E: 1000, nu: 0.25}]\n"
      "integrator: {type: velocity_verlet, dt: 1e-3}\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  P.x[1] = P.x[0] + 0.9;  // compressed by 0.1: spring 1.0, Hertz would add much more
  b.sim->update_neighbors(true);
  EXPECT_EQ(b.world().contacts.size(), 0u);
  b.sim->compute_forces();
  EXPECT_NEAR(P.fx[1], 10.0 * 0.1, 1e-12);
  b.world().break_bond(0, 0, fracdem::BreakCause::Other);
  b.sim->update_neighbors();  // a break forces a rebuild
  ASSERT_EQ(b.world().contacts.size(), 1u);
  b.sim->compute_forces();
  const double Es = 1000 / (2 * (1 - 0.25 * 0.25));
  EXPECT_NEAR(P.fx[1], 4.0 / 3.0 * Es * std::sqrt(0.25) * std::pow(0.1, 1.5), 1e-9);
}

TEST(Hertz, ContactStagesOnlyInScenesWithAContactLaw) {
  auto b = build(pair(1.0, "", "integrator: {type: velocity_verlet, dt: 1e-4}\nstop: {max_steps: 1}\n"));
  std::vector<std::string> names;
  for (auto& s : b.sim->stages()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"II predictor", "II.5 neighbors", "III forces", "IV corrector",
                                             "VI updates", "VII observe"}));
  EXPECT_NE(b.sim->stages()[2].detail.find("hertz_disk"), std::string::npos);
  EXPECT_FALSE(b.world().particles.has_rotations) << "no friction: no rotations";
  ASSERT_NE(b.sim->broad_phase(), nullptr);
  EXPECT_DOUBLE_EQ(b.sim->broad_phase()->skin(), 0.2 * kR);  // default: 0.2 × largest radius
}

TEST(Hertz, TangentialSpringLoadsElasticallyThenSlidesAtTheCoulombLimit) {
  // Disk 0 clamped, disk 1 pressed against it (overlap d) and moved along the
  // tangent at speed v: F_t = k_t v t with k_t = kt_ratio · 2 E* √(R* δ), until
  // it reaches μ F_n, then stays there (sliding).
  const double d = 1e-3, v = 1e-4, dt = 1e-3, kt_ratio = 0.8, mu = 0.3;
  auto b = build(pair(1.0 - d, ", mu: " + num(mu) + ", kt_ratio: " + num(kt_ratio),
                      "integrator: {type: velocity_verlet, dt: " + num(dt) + "}\n"
                      "loading:\n"
                      "  - {type: velocity, group: {x_below: 0.1}, v: [0, 0], dofs: xyt}\n"
                      "  - {type: velocity, group: {x_above: 0.5}, v: [0, " + num(v) + "], dofs: xyt}\n"
                      "stop: {max_steps: 1}\n"));
  b.sim->prepare();
  const auto& C = b.world().contacts;
  ASSERT_EQ(C.size(), 1u);
  ASSERT_FALSE(C.slip.empty());
  const double fn = 4.0 / 3.0 * kEstar * std::sqrt(kR / 2) * std::pow(d, 1.5);
  const double kt = kt_ratio * 2 * kEstar * std::sqrt(kR / 2 * d);
  const double t_slip = mu * fn / (kt * v);
  bool slid = false;
  for (int s = 1; s <= static_cast<int>(3 * t_slip / dt); ++s) {
    b.sim->step();
    const double t = b.world().time;
    // Tangential part of the force on disk 0, along t = (−n_y, n_x) of the centre line.
    const auto& P = b.world().particles;
    const double l = std::hypot(P.x[1] - P.x[0], P.y[1] - P.y[0]);
    const double nx = (P.x[1] - P.x[0]) / l, ny = (P.y[1] - P.y[0]) / l;
    const double ft_on_0 = -C.fxi[0] * ny + C.fyi[0] * nx;  // disk 1 drags disk 0 along +t
    if (t < 0.9 * t_slip) {
      // The centre line turns by v t / l: the overlap and the frame change to second order.
      EXPECT_NEAR(ft_on_0, kt * v * t, 1e-3 * kt * v * t + 1e-15) << "t = " << t;
    } else if (t > 1.1 * t_slip) {
      EXPECT_NEAR(ft_on_0, mu * C.normal_force[0], 1e-9 * fn) << "t = " << t;
      slid = true;
    }
  }
  EXPECT_TRUE(slid);
  EXPECT_GT(C.slip[0], 0.0);
  // A pair that opens forgets its history: disk 1 now also leaves along the
  // normal and is apart after d / v_x = 1 s.
  auto apart = build(pair(1.0 - d, ", mu: " + num(mu) + ", kt_ratio: " + num(kt_ratio),
                          "integrator: {type: velocity_verlet, dt: " + num(dt) + "}\n"
                          "loading:\n"
                          "  - {type: velocity, group: {x_below: 0.1}, v: [0, 0], dofs: xyt}\n"
                          "  - {type: velocity, group: {x_above: 0.5}, v: [" + num(d) + ", " + num(v) + "], dofs: xyt}\n"
                          "stop: {max_steps: 1}\n"));
  apart.sim->prepare();
  const auto& A = apart.world().contacts;
  for (int s = 0; s < 500; ++s) apart.sim->step();
  ASSERT_GT(A.overlap[0], 0.0);
  EXPECT_GT(A.slip[0], 0.0);
  for (int s = 0; s < 600; ++s) apart.sim->step();
  EXPECT_EQ(A.overlap[0], 0.0);
  EXPECT_EQ(A.slip[0], 0.0);
}
