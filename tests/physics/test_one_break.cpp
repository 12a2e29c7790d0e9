// The exact one-break-at-a-time driver (quasi_static method one_break,
// docs/physics.md "One break at a time") and what it rests on: the bond laws'
// linear stiffness against their own forces, the breaking rule's critical load
// factor against its own check(), the linear solve against the damped
// relaxation, fragments and mechanisms, the first break of a chain, refusals.

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "harness.hpp"
#include "linear_statics.hpp"

namespace fs = std::filesystem;
using fracdem::test::build;
using fracdem::test::build_error;

namespace {

// A triangular lattice of timoshenko beams (bonds at 0°, 60°, 120°) or springs.
std::string small_lattice(const std::string& bond) {
  return "fracdem: 1\nseed: 3\n"
         "model: {type: triangular_lattice, nx: 4, ny: 3, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
         "bonds: [" + bond + "]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n";
}

// For a random small displacement u of every dof, the forces the law computes
// in the displaced state are −K u to O(u²) per element: with |u| ~ 1e-7 of the
// spacing the relative error is ~1e-7; 1e-5 leaves room for the rounding of
// forces ~1e-7 computed from positions ~1 (1e-16/1e-7 ~ 1e-9).
void expect_stiffness_matches_forces(const std::string& bond, int dofs) {
  auto b = build(small_lattice(bond));
  auto& P = b.world().particles;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-1e-7, 1e-7);
  for (std::size_t p = 0; p < P.n; ++p) {
    P.x[p] += d(rng), P.y[p] += d(rng);
    if (P.has_rotations) P.theta[p] += d(rng);
  }
  b.sim->compute_forces();
  const auto& tab = b.world().bonds[0];
  const fracdem::BondLaw* law = b.sim->plugins().bond_laws[0];
  ASSERT_EQ(law->linear_stiffness_dofs(), dofs);
  const int ne = 2 * dofs;
  std::vector<double> K(static_cast<std::size_t>(ne * ne));
  for (std::size_t e = 0; e < tab.size(); ++e) {
    law->linear_stiffness(P, tab, e, K.data());
    const std::uint32_t i = tab.i[e], j = tab.j[e];
    std::vector<double> u = {P.x[i] - P.x0[i], P.y[i] - P.y0[i], P.x[j] - P.x0[j], P.y[j] - P.y0[j]};
    std::vector<double> f = {tab.fxi[e], tab.fyi[e], -tab.fxi[e], -tab.fyi[e]};
    if (dofs == 3) {
      u = {u[0], u[1], P.theta[i] - P.theta0[i], u[2], u[3], P.theta[j] - P.theta0[j]};
      f = {f[0], f[1], tab.ti[e], f[2], f[3], tab.tj[e]};
    }
    double norm = 0, err = 0;
    for (int r = 0; r < ne; ++r) {
      double ku = 0;
      for (int c = 0; c < ne; ++c) ku += K[r * ne + c] * u[c];
      norm = std::max(norm, std::fabs(ku));
      err = std::max(err, std::fabs(ku + f[r]));
    }
    EXPECT_LE(err, 1e-5 * norm) << "bond " << e;
    for (int r = 0; r < ne; ++r)  // symmetric
      for (int c = 0; c < ne; ++c) EXPECT_DOUBLE_EQ(K[r * ne + c], K[c * ne + r]);
  }
}

// A chain of 5 springs between a clamped and a pulled particle (square lattice
// one row high): every bond's strain is the applied strain, exactly.
std::string chain(const std::string& qs_extra) {
  return "fracdem: 1\nseed: 5\n"
         "model: {type: square_lattice, nx: 6, ny: 1, spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: central_spring, k: 1.0}]\n"
         "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}}}]\n"
         "integrator: {type: velocity_verlet, dt: 0.1}\n"
         "loading:\n"
         "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}\n"
         "  - {type: velocity, group: {x_above: 4.5}, v: [1.0, 0]}\n"
         "damping: {type: viscous, gamma: 0.3}\n"
         "quasi_static: {method: one_break, strain_step: 1.0e-4, max_strain: 0.05" + qs_extra + "}\n"
         "output: [{type: csv, every: 1}]\nstop: {}\n";
}

}  // namespace

TEST(LinearStiffness, CentralSpringIsItsForcesLinearised) {
  expect_stiffness_matches_forces("{type: central_spring, k: 2.5}", 2);
}

TEST(LinearStiffness, TimoshenkoBeamIsItsForcesLinearised) {
  // Shear correction 5/6 and a thick beam: Φ = 12 EI/(κ G A l²) is not small.
  expect_stiffness_matches_forces("{type: timoshenko_beam, E: 3.0, width: 0.4, shear_factor: 0.8333333333333334}", 3);
}

TEST(CriticalLoad, StrainRotationBreaksJustAboveAndNotJustBelow) {
  // (ε1, φ_i1, φ_j1) per unit load: strain alone, rotation alone, both (the quadratic).
  const double cases[][3] = {{0.01, 0, 0}, {0, 0.02, -0.05}, {0.004, -0.03, 0.01}, {0.02, 0.001, 0}};
  for (const auto& c : cases) {
    double lambda = 0;
    fracdem::BreakCause cause{};
    {
      auto b = build(small_lattice("{type: timoshenko_beam, E: 1.0, width: 0.1}") +
                     "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}}, theta_max: "
                     "{weibull: {scale: 0.02, shape: 3}}}]\n");
      ASSERT_TRUE(b.sim->plugins().fracture[0]->gives_critical_loads());
      ASSERT_TRUE(b.sim->plugins().fracture[0]->critical_load(b.world(), 0, 2, c[0], c[1], c[2], lambda, cause));
    }
    ASSERT_TRUE(std::isfinite(lambda) && lambda > 0);
    for (double f : {1 + 1e-9, 1 - 1e-9}) {
      auto b = build(small_lattice("{type: timoshenko_beam, E: 1.0, width: 0.1}") +
                     "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}}, theta_max: "
                     "{weibull: {scale: 0.02, shape: 3}}}]\n");
      auto& t = b.world().bonds[0];
      t.strain[2] = lambda * f * c[0], t.phi_i[2] = lambda * f * c[1], t.phi_j[2] = lambda * f * c[2];
      const std::size_t n = b.sim->check_fracture();
      EXPECT_EQ(n, f > 1 ? 1u : 0u) << "eps1 " << c[0] << " phi " << c[1] << " " << c[2];
      if (n == 1) {
        EXPECT_EQ(b.world().breaks[0].cause, cause);
      }
    }
  }
  // Compression and no rotation never break.
  auto b = build(small_lattice("{type: timoshenko_beam, E: 1.0, width: 0.1}") +
                 "fracture: [{type: strain_rotation, eps_max: 0.01, theta_max: 0.02}]\n");
  double lambda = 0;
  fracdem::BreakCause cause{};
  ASSERT_TRUE(b.sim->plugins().fracture[0]->critical_load(b.world(), 0, 0, -0.5, 0, 0, lambda, cause));
  EXPECT_TRUE(std::isinf(lambda));
}

TEST(OneBreak, ChainBreaksFirstAtItsWeakestThreshold) {
  // Every bond of the chain carries the applied strain λ, so the first event is
  // at λ = min ε_max over the bonds, and it is that bond that breaks; the chain
  // is then in two and nothing else can break.
  auto b = build(chain(""));
  const auto& tab = b.world().bonds[0];
  const fracdem::FractureLaw* law = b.sim->plugins().fracture[0];
  double weakest = std::numeric_limits<double>::infinity();
  std::uint32_t which = 0;
  for (std::uint32_t e = 0; e < tab.size(); ++e) {
    double l;
    fracdem::BreakCause c;
    ASSERT_TRUE(law->critical_load(b.world(), 0, e, 1.0, 0, 0, l, c));  // ε1 = 1: λ* = ε_max
    if (l < weakest) weakest = l, which = e;
  }
  const fs::path dir = fs::temp_directory_path() / "fracdem_one_break_chain";
  const auto r = fracdem::test::run_quiet(b, dir.string());
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  ASSERT_EQ(b.world().breaks.size(), 1u);
  EXPECT_EQ(b.world().breaks[0].bond, which);
  EXPECT_NEAR(b.world().breaks[0].strain, weakest, 1e-12 * weakest);
  // The law's own strain at the break (the nonlinear (l − l0)/l0 of the state
  // x0 + u): the same to rounding on a straight chain.
  EXPECT_NEAR(b.world().breaks[0].bond_strain, weakest, 1e-12 * weakest);
  const auto t = fracdem::test::read_csv((dir / "observables.csv").string());
  ASSERT_GE(t.size(), 2u);
  EXPECT_EQ(t["load_step"][1], 1.0);
  EXPECT_NEAR(t["strain"][1], weakest, 1e-12 * weakest);
  EXPECT_EQ(t["broken_bonds"][1], 1.0);
  EXPECT_EQ(b.world().step, 1);  // the step counter counts events
}

TEST(OneBreak, LinearSolveIsTheDampedRelaxationsEquilibrium) {
  // An intact spring lattice pulled at both ends: the damped quasi-static
  // relaxation to E_kin ≤ 1e-14 E_pot against the linear solve at the same
  // strain. They differ by the geometric nonlinearity, O(ε) relative to the
  // displacement (ε = 1e-4), and by the relaxation's residual: 2e-3 of the
  // largest displacement bounds both.
  const double strain = 1e-4;
  auto b = build(fracdem::test::lattice(12, 5) +
                 "integrator: {type: velocity_verlet, dt: 0.25}\n"
                 "loading:\n"
                 "  - {type: velocity, group: {x_below: 0.75}, v: [-1.0, 0], dofs: x}\n"
                 "  - {type: velocity, group: {x_above: 10.75}, v: [1.0, 0], dofs: xy}\n"
                 "damping: {type: viscous, gamma: 0.3}\n"
                 "quasi_static: {strain_step: 1.0e-4, max_strain: 1.0e-4, kinetic_energy_ratio: 1.0e-14, "
                 "quiet_steps: 100}\nstop: {}\n");
  const auto lin = fracdem::linear_equilibrium(*b.sim, strain);
  const auto r = fracdem::test::run_quiet(b);
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  ASSERT_NEAR(b.sim->current_strain(), strain, 1e-15);
  const auto& P = b.world().particles;
  double umax = 0, err = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    umax = std::max({umax, std::fabs(P.x[p] - P.x0[p]), std::fabs(P.y[p] - P.y0[p])});
    err = std::max({err, std::fabs(P.x[p] - lin.x[p]), std::fabs(P.y[p] - lin.y[p])});
  }
  EXPECT_GT(umax, 0);
  EXPECT_LE(err, 2e-3 * umax) << "largest displacement " << umax;
}

TEST(OneBreak, FragmentsAtRestAndMechanismsPinned) {
  // The chain with its bonds 1 and 3 broken: particles 2 and 3 are a fragment
  // no loading holds, and the y dofs of the free particles 1 and 4 have no
  // stiffness at all (a chain along x). The solve must neither fail nor move
  // the fragment; the held parts follow their groups rigidly.
  auto b = build(chain(""));
  auto& w = b.world();
  w.bonds[0].broken[1] = 4, w.bonds[0].broken[3] = 4;
  auto& P = w.particles;
  P.x[2] += 0.25, P.x[3] += 0.25;  // the fragment where a break left it
  fracdem::LinearStatics ls(w, b.sim->plugins());
  const auto up = ls.prescribed(w, b.sim->plugins(), 1.0);
  const auto s = ls.solve(w, b.sim->plugins(), up);
  EXPECT_EQ(s.frozen, 4u);  // x, y of particles 2 and 3
  EXPECT_EQ(s.pinned, 2u);  // the y dofs of particles 1 and 4
  for (double v : s.unit) EXPECT_TRUE(std::isfinite(v));
  ls.set_state(w, s, 0.01);
  EXPECT_DOUBLE_EQ(P.x[2], P.x0[2] + 0.25);
  EXPECT_DOUBLE_EQ(P.x[3], P.x0[3] + 0.25);
  EXPECT_DOUBLE_EQ(P.x[1], P.x0[1]);           // with the clamped end
  EXPECT_NEAR(P.x[4] - P.x0[4], P.x[5] - P.x0[5], 1e-15);  // with the pulled end
  // A lattice with a particle dangling on one spring (a mechanism) solves and
  // the free particles are in equilibrium there.
  auto L = build(fracdem::test::lattice(8, 4) +
                 "integrator: {type: velocity_verlet, dt: 0.25}\n"
                 "loading:\n"
                 "  - {type: velocity, group: {x_below: 0.75}, v: [0, 0]}\n"
                 "  - {type: velocity, group: {x_above: 6.75}, v: [1.0, 0]}\n"
                 "quasi_static: {strain_step: 1.0e-4, max_strain: 1.0e-4}\nstop: {}\n");
  auto& lw = L.world();
  auto& lt = lw.bonds[0];
  // Break all bonds of one interior particle but one.
  const std::uint32_t dangling = lt.i[lt.size() / 2];
  bool kept = false;
  for (std::size_t e = 0; e < lt.size(); ++e)
    if (lt.i[e] == dangling || lt.j[e] == dangling) {
      if (kept) lt.broken[e] = 4;
      kept = true;
    }
  fracdem::LinearStatics ll(lw, L.sim->plugins());
  const auto sl = ll.solve(lw, L.sim->plugins(), ll.prescribed(lw, L.sim->plugins(), 1.0));
  EXPECT_GE(sl.pinned, 1u);
  ll.set_state(lw, sl, 1e-4);
  L.sim->compute_forces();
  double fmax = 0, f = 0;
  for (std::size_t e = 0; e < lt.size(); ++e) fmax = std::max(fmax, std::fabs(lt.axial_force[e]));
  const auto& LP = lw.particles;
  for (std::size_t p = 0; p < LP.n; ++p) {
    if (LP.inv_mass_x[p] != 0) f = std::max(f, std::fabs(LP.fx[p]));
    if (LP.inv_mass_y[p] != 0) f = std::max(f, std::fabs(LP.fy[p]));
  }
  // Out of balance: the nonlinearity of the forces at ε = 1e-4, ~1e-4 of the bond forces.
  EXPECT_LE(f, 1e-3 * fmax);
}

TEST(OneBreak, RefusesWhatItCannotTreatExactly) {
  const std::string base = chain("");
  auto refused = [&](const std::string& scene, const std::string& why) {
    const std::string e = build_error(scene);
    EXPECT_NE(e.find("test-scene"), std::string::npos) << e;
    EXPECT_NE(e.find("quasi_static.method"), std::string::npos) << e;
    EXPECT_NE(e.find("one_break"), std::string::npos) << e;
    EXPECT_NE(e.find(why), std::string::npos) << e;
  };
  refused(base + "contacts: [{type: hertz_disk, E: 1.0, nu: 0.3}]\n", "contacts[0] (hertz_disk) is a contact law");
  refused(base + "gravity: {g: [0, -1]}\n", "gravity");
  std::string forced = base;
  forced.replace(forced.find("{type: velocity, group: {x_above: 4.5}, v: [1.0, 0]}"),
                 std::string("{type: velocity, group: {x_above: 4.5}, v: [1.0, 0]}").size(),
                 "{type: velocity, group: {x_above: 4.5}, v: [1.0, 0]}\n  - {type: force, group: {x_above: 2.5}, F: [1, 0]}");
  refused(forced, "loading[2] (force) applies forces");
  std::string energy = base;
  energy.replace(energy.find("{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}}}"),
                 std::string("{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}}}").size(),
                 "{type: energy_threshold, energy_max: 1.0}");
  refused(energy, "fracture[0] (energy_threshold) gives no critical load factor");
}
