// Relaxation by FIRE (framework/src/fire.cpp, quasi_static.relaxation: fire):
// it finds the static equilibrium of a stretched lattice, the same one damped
// relaxation finds; a load step after the lattice has broken in two (its
// halves floppy, the stored energy near zero) converges by the force
// residual; and scenes FIRE cannot move are refused.

#include <algorithm>
#include <cmath>

#include "harness.hpp"
#include "linear_statics.hpp"
#include "pulled_lattice.hpp"

using fracdem::test::build;
using fracdem::test::build_error;
using fracdem::test::Table;

namespace {

std::string pulled(const std::string& qs, const std::string& more = "") {
  return fracdem::test::pulled_lattice(qs, more);
}

Table run(fracdem::test::Built& b, const std::string& name) { return fracdem::test::run_observed(b, "fire_" + name); }

}  // namespace

TEST(Fire, FindsTheAffineContractionOfAStretchedLattice) {
  // Every particle's x follows the stretch (dofs: axis), y is free. In a
  // triangular lattice of central springs the field ε_yy = −e/3 leaves the
  // inclined bonds unstretched and every node in balance, the free top and
  // bottom rows included (the lattice's Poisson ratio 1/3, docs/physics.md):
  // the exact equilibrium for small strain; at e = 1e-3 the geometric
  // nonlinearity moves the nodes by O(e² H) ≈ 1e-5. The centre of mass stays
  // where it was (the internal forces sum to zero, and FIRE's mixing and its
  // step back keep the total momentum at zero).
  std::string scene = fracdem::test::lattice(20, 6) +
                      "integrator: {type: velocity_verlet, dt: 0.25}\n"
                      "loading: [{type: stretch, group: {all: true}, axis: x, strain_rate: 1.0, dofs: axis}]\n"
                      "quasi_static: {strain_step: 5.0e-4, max_strain: 1.0e-3, relaxation: fire, force_tolerance: 1.0e-9}\n"
                      "output: [{type: csv, every: 1}]\n"
                      "stop: {}\n";
  auto b = build(scene);
  const Table t = run(b, "contraction");
  ASSERT_EQ(t.size(), 3u);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t["relaxed"][k], 1.0) << "load step " << k;
  const auto& P = b.world().particles;
  const double e = t["strain"].back();
  ASSERT_NEAR(e, 1.0e-3, 1e-15);
  double yc = 0;
  for (std::size_t p = 0; p < P.n; ++p) yc += P.y0[p];
  yc /= static_cast<double>(P.n);
  double worst = 0, amplitude = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    worst = std::max(worst, std::fabs(P.y[p] - (yc + (1 - e / 3) * (P.y0[p] - yc))));
    amplitude = std::max(amplitude, std::fabs(P.y[p] - P.y0[p]));
  }
  EXPECT_GT(amplitude, 5e-4) << "the lattice contracted";
  EXPECT_LT(worst, 2e-5) << "y against the affine contraction e/3 (contraction " << amplitude << ")";
}

TEST(Fire, FindsTheEquilibriumDampedRelaxationFinds) {
  // End columns pulled along x, everything else free: no closed form (the
  // ends are not affine), but one equilibrium, which damped relaxation to a
  // tight energy ratio finds too. Each solves it to about 1e-9 of the
  // displacements (1e-3 × 10); they must agree far below the strain's effect.
  auto fire = build(pulled("{strain_step: 5.0e-4, max_strain: 1.0e-3, relaxation: fire, force_tolerance: 1.0e-10}"));
  const Table t = run(fire, "fire");
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t["relaxed"][k], 1.0) << "load step " << k;
  auto damped = build(pulled("{strain_step: 5.0e-4, max_strain: 1.0e-3, kinetic_energy_ratio: 1.0e-16}"));
  const Table td = run(damped, "damped");
  const auto& P = fire.world().particles;
  const auto& D = damped.world().particles;
  double diff = 0, moved = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    diff = std::max({diff, std::fabs(P.x[p] - D.x[p]), std::fabs(P.y[p] - D.y[p])});
    moved = std::max(moved, std::fabs(P.x[p] - P.x0[p]));
  }
  EXPECT_GT(moved, 5e-3);
  EXPECT_LT(diff, 1e-7) << "FIRE and damped relaxation disagree";
  std::printf("FIRE %g steps, damped %g steps for the same two load steps; largest difference %.2e\n",
              t["step"].back(), td["step"].back(), diff);
}

TEST(Fire, ReachesTheLinearSolveOfTheExactReference) {
  // The same lattice at a strain of 1e-4, against the linear statics of
  // quasi_static method one_break (Eigen's LDLT on the assembled stiffness,
  // linear_statics.hpp): they differ by the geometric nonlinearity, O(e² L) ≈
  // 2e-7 at e = 1e-4 and L = 20, and by FIRE's residual, far below that.
  auto b = build(pulled("{strain_step: 1.0e-4, max_strain: 1.0e-4, relaxation: fire, force_tolerance: 1.0e-10}"));
  const auto lin = fracdem::linear_equilibrium(*b.sim, 1.0e-4);
  const Table t = run(b, "linear");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t["relaxed"][1], 1.0);
  const auto& P = b.world().particles;
  ASSERT_EQ(lin.x.size(), P.n);
  // Up to a rigid translation along y: the lattice is free in y, the linear
  // solve holds that zero mode at one dof, FIRE at the centre of mass.
  double shift = 0;
  for (std::size_t p = 0; p < P.n; ++p) shift += (P.y[p] - lin.y[p]) / static_cast<double>(P.n);
  double diff = 0, moved = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    diff = std::max({diff, std::fabs(P.x[p] - lin.x[p]), std::fabs(P.y[p] - lin.y[p] - shift)});
    moved = std::max(moved, std::fabs(lin.x[p] - P.x0[p]));
  }
  EXPECT_GT(moved, 5e-4);
  EXPECT_LT(diff, 1e-6) << "FIRE's equilibrium against the linear solve (largest displacement " << moved << ")";
  std::printf("FIRE against the linear solve: %.2e of a displacement of %.2e\n", diff, moved);
}

TEST(Fire, ALatticeBrokenInTwoConvergesByTheForceResidual) {
  // Weak bonds break and the lattice parts in two (or hangs on a chain that
  // rotates freely, a hinge): the pieces hang on their end columns, free in y,
  // their stored energy near zero. The criterion on E_kin / E_pot waits for
  // round-off there (each such load step ran the 50,000 steps of
  // max_relax_steps under damped relaxation); the force residual, relative to
  // the largest force the lattice carried, does not. Every load step relaxes,
  // within a bound far below max_relax_steps.
  auto b = build(pulled("{strain_step: 2.0e-3, max_strain: 0.06, relaxation: fire, max_relax_steps: 50000}",
                        "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}}]\n"));
  const Table t = run(b, "broken");
  ASSERT_GT(t.size(), 20u);
  EXPECT_GT(t["broken_bonds"].back(), 0.0);
  double longest = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t["relaxed"][k], 1.0) << "load step " << t["load_step"][k];
    longest = std::max(longest, t["relax_steps"][k]);
  }
  EXPECT_LT(longest, 10000.0) << "a load step took " << longest << " FIRE steps (a fifth of max_relax_steps)";
  // The floppy state was there: load steps whose lattice carried (almost) no stress.
  const double peak = *std::max_element(t["stress"].begin(), t["stress"].end());
  std::size_t floppy = 0;
  for (std::size_t k = 1; k < t.size(); ++k) floppy += std::fabs(t["stress"][k]) < 1e-4 * peak;
  EXPECT_GE(floppy, 5u) << "the lattice never hung loose";
}

TEST(Fire, NeedsAStatelessIntegratorAndSaneTimeStepBounds) {
  std::string s = pulled("{strain_step: 1.0e-3, max_strain: 2.0e-3, relaxation: fire}");
  s.replace(s.find("integrator: {type: velocity_verlet, dt: 0.25}"), 45, "integrator: {type: gear5, dt: 0.25}");
  const std::string e = build_error(s);
  EXPECT_NE(e.find("quasi_static.relaxation"), std::string::npos) << e;
  EXPECT_NE(e.find("velocity_verlet"), std::string::npos) << e;
  const std::string f = build_error(pulled("{strain_step: 1.0e-3, max_strain: 2.0e-3, relaxation: fire, fire_dt_max: 0.5}"));
  EXPECT_NE(f.find("fire_dt_min <= 1 <= fire_dt_max"), std::string::npos) << f;
}
