// The quasi-static methods against the exact reference (docs/physics.md
// "Breaks during relaxation", "The proportional predictor"): on a lattice with
// Weibull thresholds, the first break of FIRE and of damped relaxation
// converges to the one_break driver's as the strain step shrinks; and the
// proportional predictor starts each load step at its equilibrium, before and
// after bonds broke, so such a load step relaxes at the first check.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "harness.hpp"
#include "pulled_lattice.hpp"

using fracdem::test::build;
using fracdem::test::Table;

namespace {

// The pulled lattice (pulled_lattice.hpp) with Weibull strain thresholds of
// scale `scale`: the first break at a strain of about 0.6 scale (the weakest
// of ~300 bonds, shape 4).
std::string pulled(const std::string& qs, double scale) {
  return fracdem::test::pulled_lattice(
      qs, "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: " + std::to_string(scale) + ", shape: 4}}}]\n");
}

Table run(const std::string& scene, const std::string& name) {
  auto b = build(scene);
  return fracdem::test::run_observed(b, "qsm_" + name);
}

// The elements broken, in the order they broke, up to `n`.
std::vector<std::uint64_t> broken_elements(const std::string& scene, const std::string& name, std::size_t n) {
  auto b = build(scene);
  fracdem::test::run_observed(b, "qsm_" + name);
  std::vector<std::uint64_t> ids;
  for (const auto& e : b.world().breaks)
    if (ids.size() < n) ids.push_back(e.element);
  return ids;
}

// The strain of the first row with a broken bond (NaN if none broke).
double first_break(const Table& t) {
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t["broken_bonds"][k] > 0) return t["strain"][k];
  return std::nan("");
}

}  // namespace

TEST(QuasiStaticMethods, FirstBreakConvergesToTheExactReference) {
  // one_break raises the load to where the weakest element reaches its
  // threshold exactly: ε*. A method that breaks bonds only in equilibrium
  // (FIRE) breaks at the first load step at or past ε*: ε* ≤ ε(h) < ε* + h up
  // to its residual, which is far below h here (tolerance 1e-8 of the bond
  // force, the strain to ~1e-8 relative). Damped relaxation breaks bonds on
  // its way too: the released wave or an overshoot of the first swing can
  // break the bond a little before ε*, so it is held to |ε(h) − ε*| ≤ h; it
  // converges all the same.
  const double scale = 1e-3;
  const Table ref = run(pulled("{method: one_break, strain_step: 1.0e-5, max_strain: 1.0e-3, until: "
                               "[{observable: broken_bonds, at_least: 1}]}",
                               scale),
                        "reference");
  const double exact = first_break(ref);
  ASSERT_TRUE(std::isfinite(exact)) << "no bond broke under one_break";
  ASSERT_GT(exact, 1e-4);
  for (const double h : {4.0e-5, 2.0e-5, 1.0e-5}) {
    char qs[300];
    std::snprintf(qs, sizeof qs,
                  "{strain_step: %g, max_strain: 1.0e-3, relaxation: fire, force_tolerance: 1.0e-8, predictor: "
                  "proportional, until: [{observable: broken_bonds, at_least: 1}]}",
                  h);
    const double fire = first_break(run(pulled(qs, scale), "fire"));
    EXPECT_GE(fire, exact * (1 - 1e-7)) << "FIRE broke a bond before its equilibrium strain reached it, h = " << h;
    EXPECT_LT(fire, exact + h) << "FIRE missed the first break by more than one step, h = " << h;
    std::snprintf(qs, sizeof qs,
                  "{strain_step: %g, max_strain: 1.0e-3, kinetic_energy_ratio: 1.0e-12, affine: true, until: "
                  "[{observable: broken_bonds, at_least: 1}]}",
                  h);
    const double damped = first_break(run(pulled(qs, scale), "damped"));
    EXPECT_LE(std::fabs(damped - exact), h) << "damped relaxation, h = " << h;
    std::printf("h = %.0e: first break at %.8f (FIRE), %.8f (damped), %.8f exact\n", h, fire, damped, exact);
  }
}

TEST(QuasiStaticMethods, FireBreaksAnAvalancheInTheExactOrder) {
  // With avalanche most_critical (the default for strain_rotation) a round at
  // equilibrium breaks only the most overloaded element, as one_break does:
  // the same elements break in the same order, the avalanches included
  // (where the load step's equilibrium strain passes several thresholds,
  // one_break's order by critical load is FIRE's order by overload).
  const std::size_t n = 16;  // the lattice parts in two at the 16th
  const auto exact = broken_elements(pulled("{method: one_break, strain_step: 1.0e-5, max_strain: 1.0e-3, until: "
                                            "[{observable: broken_bonds, at_least: 16}]}",
                                            1e-3),
                                     "order_reference", n);
  ASSERT_EQ(exact.size(), n);
  const auto fire = broken_elements(pulled("{strain_step: 1.0e-5, max_strain: 1.0e-3, relaxation: fire, force_tolerance: "
                                           "1.0e-8, predictor: proportional, until: [{observable: broken_bonds, "
                                           "at_least: 16}]}",
                                           1e-3),
                                    "order_fire", n);
  ASSERT_EQ(fire.size(), n);
  std::size_t same = 0;
  while (same < n && fire[same] == exact[same]) ++same;
  EXPECT_EQ(same, n) << "FIRE's break " << same << " is element " << fire[same] << ", one_break's " << exact[same];
}

TEST(QuasiStaticMethods, ProportionalPredictorStartsAtTheNextEquilibrium) {
  // Linear springs and loads at constant rates from zero: with its present
  // bonds the lattice's equilibrium displacement is proportional to the load,
  // so scaling the last one by the ratio of the loads is the new equilibrium,
  // also after breaks. What is left is the geometric nonlinearity, a residual
  // of about Δε·L ≈ 1e-4 of the force scale here, below force_tolerance 1e-3:
  // a load step that breaks nothing relaxes at its first check. Near a
  // mechanism (a piece about to come loose turns on a last bond) the response
  // is not linear and a few load steps take longer; 95 % is the bar. Without
  // the predictor (only the ends move) the same load steps take many checks.
  const std::string common = "strain_step: 5.0e-6, max_strain: 1.5e-3, relaxation: fire, force_tolerance: 1.0e-3";
  const Table with = run(pulled("{" + common + ", predictor: proportional, affine: true}", 1e-3), "predicted");
  const Table without = run(pulled("{" + common + "}", 1e-3), "unpredicted");
  ASSERT_GT(with["broken_bonds"].back(), 3.0) << "the lattice should have broken a few bonds";
  // Load steps k >= 2 that break nothing: how many relax at the first check (10 steps).
  struct Count {
    std::size_t quiet = 0, first = 0, after_breaks = 0;
  };
  auto count = [](const Table& t) {
    Count c;
    for (std::size_t k = 2; k < t.size(); ++k) {
      EXPECT_EQ(t["relaxed"][k], 1.0) << "load step " << k;
      if (t["broken_bonds"][k] != t["broken_bonds"][k - 1]) continue;  // its breaks need relaxing
      ++c.quiet;
      c.first += t["relax_steps"][k] == 10.0;
      c.after_breaks += t["broken_bonds"][k] > 0 && t["relax_steps"][k] == 10.0;
    }
    return c;
  };
  const Count w = count(with), wo = count(without);
  EXPECT_GT(w.quiet, 100u);
  EXPECT_GE(w.first, 0.95 * static_cast<double>(w.quiet)) << "with the predictor";
  EXPECT_GT(w.after_breaks, 100u) << "the predictor must hold after breaks too";
  EXPECT_LE(wo.first, 0.2 * static_cast<double>(wo.quiet)) << "without the predictor";
  std::printf("first check: %zu of %zu quiet load steps with the predictor (%zu after breaks), %zu of %zu without\n",
              w.first, w.quiet, w.after_breaks, wo.first, wo.quiet);
}

TEST(QuasiStaticMethods, MostCriticalNeedsCriticalLoadsFromEveryFractureLaw) {
  // energy_threshold gives no critical load factor: most_critical is refused,
  // naming the key and the law; all_overloaded runs it.
  std::string scene = pulled("{strain_step: 1.0e-4, max_strain: 2.0e-4, relaxation: fire, avalanche: most_critical}", 1e-3);
  const std::string rule = "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.001000, shape: 4}}}]";
  ASSERT_NE(scene.find(rule), std::string::npos);
  scene.replace(scene.find(rule), rule.size(), "fracture: [{type: energy_threshold, energy_max: 1.0}]");
  const std::string e = fracdem::test::build_error(scene);
  EXPECT_NE(e.find("quasi_static.avalanche"), std::string::npos) << e;
  EXPECT_NE(e.find("energy_threshold"), std::string::npos) << e;
  scene.replace(scene.find("most_critical"), 13, "all_overloaded");
  const Table t = run(scene, "all_overloaded");
  EXPECT_EQ(t.size(), 3u);
}

TEST(QuasiStaticMethods, StrainStepIsRequiredExceptByOneBreak) {
  // one_break steps from break to break: no strain step to give. Strain
  // steps without one are refused before any step, naming the key.
  const Table t = run(pulled("{method: one_break, max_strain: 1.0e-3, until: [{observable: broken_bonds, at_least: 3}]}",
                             1e-3),
                      "no_step");
  ASSERT_GE(t.size(), 2u);
  EXPECT_GE(t["broken_bonds"].back(), 3.0);
  const std::string e = fracdem::test::build_error(pulled("{max_strain: 1.0e-3}", 1e-3));
  EXPECT_NE(e.find("quasi_static.strain_step"), std::string::npos) << e;
  EXPECT_NE(e.find("required"), std::string::npos) << e;
}
