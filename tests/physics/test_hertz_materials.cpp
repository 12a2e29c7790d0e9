// Per-group materials of hertz_disk (docs/physics.md "Hertz contact of disks", Wittel et al.
// Eq. 4): two disks of different materials push with (4/3) E* √R* δ^(3/2),
// 1/E* = (1 − ν_i²)/E_i + (1 − ν_j²)/E_j; swapping the materials of the two disks
// changes nothing; later entries win where groups overlap; a sliding pair is capped at
// min(μ_i, μ_j) F_n; a group that selects no particle is a build error naming its
// key; and a scene without materials computes bit for bit what the one-material law
// computed before materials existed (its loop is copied below as the reference).

#include <algorithm>
#include <cmath>
#include <random>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

namespace {

constexpr double kE0 = 1.0e4, kNu0 = 0.3;   // material 0: every particle no entry selects
constexpr double kE1 = 2.5e5, kNu1 = 0.15;  // the entry's material

// Two loose disks of different radii (random_disks, no jitter): disk 0 centred at
// x = 0.5, disk 1 at x = 1.5, both at y = 0.5.
std::string pair(const std::string& contact_rest) {
  return "fracdem: 1\nseed: 3\n"
         "model: {type: random_disks, nx: 2, ny: 1, spacing: 1.0, r_min: 0.2, r_max: 0.5, density: 1.0, jitter: 0}\n"
         "contacts: [{type: hertz_disk, E: " + num(kE0) + ", nu: " + num(kNu0) + contact_rest + "}]\n"
         "integrator: {type: velocity_verlet, dt: 1e-4}\nstop: {max_steps: 1}\n";
}

std::string one_entry(const std::string& group) {
  return ", materials: [{group: " + group + ", E: " + num(kE1) + ", nu: " + num(kNu1) + "}]";
}

double mixed_estar(double Ea, double nua, double Eb, double nub) {
  return 1.0 / ((1 - nua * nua) / Ea + (1 - nub * nub) / Eb);
}

// Places disk 1 at overlap d from disk 0 along x and evaluates the forces.
void overlap_by(fracdem::test::Built& b, double d) {
  auto& P = b.world().particles;
  P.x[1] = P.x[0] + P.radius[0] + P.radius[1] - d;
  P.y[1] = P.y[0];
  b.sim->update_neighbors(true);
  b.sim->compute_forces();
}

}  // namespace

TEST(HertzMaterials, TwoMaterialsPushWithTheMixedEStar) {
  auto b = build(pair(one_entry("{x_above: 1}")));
  auto& P = b.world().particles;
  ASSERT_EQ(P.n, 2u);
  ASSERT_NE(P.radius[0], P.radius[1]);
  const double rstar = P.radius[0] * P.radius[1] / (P.radius[0] + P.radius[1]);
  const double es = mixed_estar(kE0, kNu0, kE1, kNu1);
  for (double d : {1e-4, 1e-3, 0.01}) {
    overlap_by(b, d);
    const double expected = 4.0 / 3.0 * es * std::sqrt(rstar) * std::pow(d, 1.5);
    EXPECT_NEAR(P.fx[1], expected, 1e-12 * expected) << "overlap " << d;
    EXPECT_NEAR(P.fx[0], -expected, 1e-12 * expected);
    EXPECT_NEAR(b.sim->potential_energy(), 8.0 / 15.0 * es * std::sqrt(rstar) * std::pow(d, 2.5),
                1e-12 * expected * d);
  }
  // Neither material alone: the mixed pair lies between the two like pairs.
  const double soft = kE0 / (2 * (1 - kNu0 * kNu0)), hard = kE1 / (2 * (1 - kNu1 * kNu1));
  EXPECT_GT(es, soft);
  EXPECT_LT(es, hard);
}

TEST(HertzMaterials, SwappingTheMaterialsOfTheTwoDisksGivesTheSameForce) {
  // Friction and damping on, with the disks moving and spinning: every slot of the pair
  // depends on the two materials only through E* = 1/(c_i + c_j) and min(μ_i, μ_j).
  const std::string rest = ", gamma_n: 4, mu: 0.3, gamma_t: 40";
  auto entry = [&](const std::string& g) {
    return rest + ", materials: [{group: " + g + ", E: " + num(kE1) + ", nu: " + num(kNu1) + ", mu: 0.6}]";
  };
  auto a = build(pair(entry("{x_above: 1}")));  // disk 1 is material 1
  auto b = build(pair(entry("{x_below: 1}")));  // disk 0 is material 1
  for (auto* s : {&a, &b}) {
    auto& P = s->world().particles;
    P.vx[0] = 0.3, P.vy[0] = -0.2, P.omega[0] = 1.5;
    P.vx[1] = -0.1, P.vy[1] = 0.4, P.omega[1] = -0.7;
    overlap_by(*s, 2e-3);
  }
  const auto &P = a.world().particles, &Q = b.world().particles;
  ASSERT_GT(std::fabs(P.fy[1]), 0.0) << "friction acts";
  EXPECT_EQ(P.fx[1], Q.fx[1]);
  EXPECT_EQ(P.fy[1], Q.fy[1]);
  EXPECT_EQ(P.fx[0], Q.fx[0]);
  EXPECT_EQ(P.torque[0], Q.torque[0]);
  EXPECT_EQ(P.torque[1], Q.torque[1]);
  EXPECT_EQ(a.sim->potential_energy(), b.sim->potential_energy());
}

TEST(HertzMaterials, LaterEntriesWinWhereGroupsOverlap) {
  // {all: true} first, then disk 1 again: disk 0 has material 1, disk 1 material 2.
  constexpr double kE2 = 7.0e6, kNu2 = 0.45;
  auto b = build(pair(", materials: [{group: {all: true}, E: " + num(kE1) + ", nu: " + num(kNu1) +
                      "}, {group: {x_above: 1}, E: " + num(kE2) + ", nu: " + num(kNu2) + "}]"));
  auto& P = b.world().particles;
  const double d = 1e-3;
  overlap_by(b, d);
  const double rstar = P.radius[0] * P.radius[1] / (P.radius[0] + P.radius[1]);
  const double expected = 4.0 / 3.0 * mixed_estar(kE1, kNu1, kE2, kNu2) * std::sqrt(rstar) * std::pow(d, 1.5);
  EXPECT_NEAR(P.fx[1], expected, 1e-12 * expected);
}

TEST(HertzMaterials, ASlidingPairIsCappedAtTheSmallerFrictionCoefficient) {
  // Global μ = 0; only the entry has friction, and still the law asks for rotations.
  auto b = build(pair(", mu: 0.2, gamma_t: 1e6, materials: [{group: {x_above: 1}, E: " + num(kE1) + ", nu: " +
                      num(kNu1) + ", mu: 0.7}]"));
  auto& P = b.world().particles;
  P.vy[1] = 1.0;  // fast sliding: m_eff γ_t |v_t| far above the cap
  overlap_by(b, 1e-3);
  const double fn = b.world().contacts.normal_force.at(0);
  ASSERT_GT(fn, 0.0);
  EXPECT_NEAR(P.fy[1], -0.2 * fn, 1e-12 * fn);  // min(0.2, 0.7), opposing the sliding
  // Global μ = 0 on disk 0: min(0, 0.5), the pair does not resist sliding.
  auto c = build(pair(", gamma_t: 10, materials: [{group: {x_above: 1}, E: " + num(kE1) + ", nu: " + num(kNu1) +
                      ", mu: 0.5}]"));
  c.world().particles.vy[1] = 1.0;
  overlap_by(c, 1e-3);
  EXPECT_GT(c.world().contacts.normal_force.at(0), 0.0);
  EXPECT_EQ(c.world().particles.fy[1], 0.0);
}

TEST(HertzMaterials, FrictionOnlyThroughAnEntryStillAsksForRotations) {
  // triangular_lattice makes no rotational degrees of freedom unless a plugin needs them.
  auto lattice_pair = [](const std::string& entry_mu) {
    return "fracdem: 1\n"
           "model: {type: triangular_lattice, nx: 2, ny: 1, spacing: 1.0, radius: 0.5, density: 1.0}\n"
           "contacts: [{type: hertz_disk, E: 1e4, nu: 0.3, gamma_t: 10, materials: [{group: {x_above: 0.5}, "
           "E: 1e5, nu: 0.2" + entry_mu + "}]}]\n"
           "integrator: {type: velocity_verlet, dt: 1e-4}\nstop: {max_steps: 1}\n";
  };
  EXPECT_FALSE(build(lattice_pair("")).world().particles.has_rotations);
  EXPECT_TRUE(build(lattice_pair(", mu: 0.5")).world().particles.has_rotations);
}

TEST(HertzMaterials, AGroupThatSelectsNoParticleIsAnErrorNamingItsKey) {
  try {
    build(pair(", materials: [{group: {x_above: 1}, E: 1e5, nu: 0.2}, {group: {y_above: 50}, E: 1e5, nu: 0.2}]"));
    FAIL() << "accepted a material group that selects nothing";
  } catch (const fracdem::BuildError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test-scene:"), std::string::npos) << m;
    EXPECT_NE(m.find("error: contacts[0].materials[1].group: selects no particle"), std::string::npos) << m;
  }
}

namespace {

// The one-material loop of hertz_disk as it was before materials (the reference
// for the bit-identity check): the same expressions in the same order.
struct Slots {
  double ov, fn, fxi, fyi, ti, tj;
};
Slots reference_pair(const fracdem::ParticleState& P, std::uint32_t i, std::uint32_t j, double E, double nu,
                     double gn, double mu, double gt) {
  const double estar = E / (2.0 * (1.0 - nu * nu));
  const double k4 = 4.0 / 3.0 * estar;
  const bool friction = mu > 0 && gt > 0;
  const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
  const double l2 = dx * dx + dy * dy;
  const double reach = P.radius[i] + P.radius[j];
  if (l2 >= reach * reach) return {0, 0, 0, 0, 0, 0};
  const double l = std::sqrt(l2);
  const double d = reach - l;
  const double nx = dx / l, ny = dy / l;
  const double rstar = P.radius[i] * P.radius[j] / reach;
  const double meff = P.mass[i] * P.mass[j] / (P.mass[i] + P.mass[j]);
  const double ai = P.radius[i] - 0.5 * d, aj = P.radius[j] - 0.5 * d;
  double vrx = P.vx[j] - P.vx[i], vry = P.vy[j] - P.vy[i];
  vrx += -P.omega[j] * (-aj * ny) - (-P.omega[i] * (ai * ny));
  vry += P.omega[j] * (-aj * nx) - P.omega[i] * (ai * nx);
  const double vn = vrx * nx + vry * ny;
  double f = k4 * std::sqrt(rstar) * d * std::sqrt(d) - gn * meff * vn;
  f = std::max(f, 0.0);
  double ft = 0.0;
  if (friction) {
    const double vt = -vrx * ny + vry * nx;
    const double cap = mu * f;
    ft = std::clamp(-meff * gt * vt, -cap, cap);
  }
  const double fjx = f * nx - ft * ny, fjy = f * ny + ft * nx;
  return {d, f, -fjx, -fjy, -ai * ft, -aj * ft};
}

}  // namespace

TEST(HertzMaterials, WithoutMaterialsTheForcesAreBitForBitThoseOfTheOneMaterialLaw) {
  // A compressed cluster with random velocities and spins, damping and friction.
  auto b = build(
      "fracdem: 1\nseed: 5\n"
      "model: {type: random_disks, nx: 8, ny: 6, spacing: 1.0, r_min: 0.45, r_max: 0.5, density: 1.0, jitter: 1}\n"
      "contacts: [{type: hertz_disk, E: 1234.567, nu: 0.2718281828, gamma_n: 3, mu: 0.5, gamma_t: 50}]\n"
      "integrator: {type: velocity_verlet, dt: 1e-4}\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  ASSERT_TRUE(P.has_rotations);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t p = 0; p < P.n; ++p) {
    P.x[p] *= 0.93, P.y[p] *= 0.93;  // squeeze: most neighbours overlap
    P.vx[p] = u(rng), P.vy[p] = u(rng), P.omega[p] = 5 * u(rng);
  }
  b.sim->update_neighbors(true);
  b.sim->compute_forces();
  const auto& t = b.world().contacts;
  std::size_t touching = 0;
#ifdef __FMA__
  const double tol = 1e-14;  // fused multiply-adds may be contracted differently in the two places
#else
  const double tol = 0.0;
#endif
  for (std::size_t c = 0; c < t.size(); ++c) {
    const Slots s = reference_pair(P, t.i[c], t.j[c], 1234.567, 0.2718281828, 3, 0.5, 50);
    touching += s.ov > 0;
    const double scale = tol * (std::fabs(s.fn) + 1e-300);
    EXPECT_NEAR(t.overlap[c], s.ov, tol * std::fabs(s.ov)) << "pair " << c;
    EXPECT_NEAR(t.normal_force[c], s.fn, scale) << "pair " << c;
    EXPECT_NEAR(t.fxi[c], s.fxi, scale) << "pair " << c;
    EXPECT_NEAR(t.fyi[c], s.fyi, scale) << "pair " << c;
    EXPECT_NEAR(t.ti[c], s.ti, scale) << "pair " << c;
    EXPECT_NEAR(t.tj[c], s.tj, scale) << "pair " << c;
  }
  EXPECT_GT(touching, P.n) << "a dense cluster: more touching pairs than particles";
}
