// The quasi-static driver (framework/src/quasi_static.cpp) and the pieces it
// rests on: the stretch loading, named particle groups, per-family fracture
// thresholds; and the errors for scenes it cannot run.

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::build;
using fracdem::test::read_csv;
using fracdem::test::Table;

using fracdem::test::build_error;

namespace {

// A lattice pulled apart at both ends by velocity loadings, run quasi-statically.
std::string pulled_lattice(const std::string& qs) {
  return fracdem::test::lattice(20, 6) +
         "integrator: {type: velocity_verlet, dt: 0.25}\n"
         "loading:\n"
         "  - {type: velocity, group: {x_below: 0.75}, v: [-3.0, 0], dofs: x}\n"
         "  - {type: velocity, group: {x_above: 18.75}, v: [1.0, 0], dofs: x}\n"
         "damping: {type: viscous, gamma: 0.3}\n"
         "quasi_static: " + qs + "\n"
         "output: [{type: csv, every: 1}]\n"
         "stop: {}\n";
}

Table run_to_csv(fracdem::test::Built& b, const std::string& name, fracdem::RunResult* out = nullptr) {
  const fs::path dir = fs::temp_directory_path() / ("fracdem_qs_" + name);
  const auto r = fracdem::test::run_quiet(b, dir.string());
  if (out) *out = r;
  EXPECT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  return read_csv((dir / "observables.csv").string());
}

}  // namespace

TEST(QuasiStatic, StrainStepsFromTwoGroupsAreExactAndRelaxed) {
  // The two groups move at different rates (3 and 1): the driver finds the load
  // time per strain step from them, so each row is one strain step exactly,
  // and the lattice is in equilibrium there: the stress is the same at both ends.
  auto b = build(pulled_lattice("{strain_step: 2.0e-4, max_strain: 1.0e-3, kinetic_energy_ratio: 1.0e-12}"));
  fracdem::RunResult r;
  const Table t = run_to_csv(b, "groups", &r);
  EXPECT_EQ(r.stop_reason, "max_strain reached");
  ASSERT_EQ(t.size(), 6u);  // load steps 0..5
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t["load_step"][k], static_cast<double>(k));
    EXPECT_NEAR(t["strain"][k], 2.0e-4 * k, 1e-15);
    EXPECT_EQ(t["relaxed"][k], 1.0);
  }
  // Equilibrium: the force on the left group balances the right one's.
  const auto& P = b.world().particles;
  double left = 0, right = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (P.x0[p] < 0.75) left += P.fx[p];
    if (P.x0[p] > 18.75) right += P.fx[p];
  }
  EXPECT_NEAR(left, -right, 1e-6 * std::fabs(right));
  EXPECT_GT(t["stress"].back(), 0.0);
}

TEST(QuasiStatic, AffineIncrementsReachTheSameEquilibrium) {
  // Moving the free particles with the increment only shortens the relaxation:
  // the recorded states agree (to the relaxation tolerance) and take fewer
  // steps. Two cases: the groups at different rates (the increment interpolates
  // between them), and the transverse ply's stretched rails (the free ends relax).
  const std::string tight = ", kinetic_energy_ratio: 1.0e-14";
  auto a = build(pulled_lattice("{strain_step: 2.0e-4, max_strain: 6.0e-4" + tight + "}"));
  auto f = build(pulled_lattice("{strain_step: 2.0e-4, max_strain: 6.0e-4, affine: true" + tight + "}"));
  const Table ta = run_to_csv(a, "plain"), tf = run_to_csv(f, "affine");
  ASSERT_EQ(ta.size(), tf.size());
  for (std::size_t k = 1; k < ta.size(); ++k) {
    EXPECT_NEAR(tf["stress"][k], ta["stress"][k], 1e-4 * ta["stress"][k]);
    EXPECT_NEAR(tf["potential_energy"][k], ta["potential_energy"][k], 1e-4 * ta["potential_energy"][k]);
  }
  fracdem::SceneOptions o;
  o.set = {"model.nx=30", "fracture=[]", "quasi_static.max_strain=1e-3", "quasi_static.strain_step=1e-4",
           "quasi_static.until=[]", "quasi_static.kinetic_energy_ratio=1e-12", "quasi_static.affine=false"};
  auto pa = build(fracdem::test::source_file("scenes/transverse_ply_small.yaml"), o);
  o.set.back() = "quasi_static.affine=true";
  auto pf = build(fracdem::test::source_file("scenes/transverse_ply_small.yaml"), o);
  const Table qa = run_to_csv(pa, "ply_plain"), qf = run_to_csv(pf, "ply_affine");
  ASSERT_EQ(qa.size(), qf.size());
  for (std::size_t k = 1; k < qa.size(); ++k) EXPECT_NEAR(qf["stress"][k], qa["stress"][k], 1e-5 * qa["stress"][k]);
  EXPECT_LT(qf["step"].back(), qa["step"].back());
  // Compression (a negative strain rate): the increment follows the imposed strain's sign.
  o.set.push_back("loading[0].strain_rate=-1");
  auto ca = build(fracdem::test::source_file("scenes/transverse_ply_small.yaml"), o);
  o.set[o.set.size() - 2] = "quasi_static.affine=false";
  auto cp = build(fracdem::test::source_file("scenes/transverse_ply_small.yaml"), o);
  const Table tca = run_to_csv(ca, "ply_compress_affine"), tcp = run_to_csv(cp, "ply_compress_plain");
  ASSERT_EQ(tca.size(), tcp.size());
  EXPECT_NEAR(tca["strain"].back(), -1e-3, 1e-15);
  for (std::size_t k = 1; k < tca.size(); ++k) {
    EXPECT_LT(tca["stress"][k], 0.0);
    EXPECT_NEAR(tca["stress"][k], tcp["stress"][k], 1e-5 * std::fabs(tcp["stress"][k]));
  }
  EXPECT_LT(tca["step"].back(), tcp["step"].back());
}

TEST(QuasiStatic, StretchHoldsTheGroupAffineAndPrescribedAtRest) {
  // A stretch of a whole lattice (every particle prescribed) is the affine field
  // itself: the stress is the lattice modulus times ε, the kinetic energy zero.
  auto b = build(fracdem::test::lattice(10, 4) +
                 "integrator: {type: velocity_verlet, dt: 0.25}\n"
                 "loading: [{type: stretch, group: {all: true}, strain_rate: 2.0}]\n"
                 "quasi_static: {strain_step: 1.0e-4, max_strain: 3.0e-4, quiet_steps: 1, check_every: 1}\n"
                 "stop: {}\n");
  const auto r = fracdem::test::run_quiet(b);
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  const auto& P = b.world().particles;
  const double c = 0.5 * (0.0 + 9.5);  // middle of the group's extent in x
  for (std::size_t p = 0; p < P.n; ++p) {
    EXPECT_NEAR(P.x[p], P.x0[p] + 3.0e-4 * (P.x0[p] - c), 1e-15);
    EXPECT_EQ(P.y[p], P.y0[p]);
    EXPECT_EQ(P.vx[p], 0.0);
  }
  const auto o = b.sim->observe();
  EXPECT_NEAR(o.get("strain"), 3.0e-4, 1e-18);
  // Clapeyron: σ ε V / 2 = E_pot for the affine (equilibrium-free) state too,
  // since σ is the work-conjugate reaction: exact up to the springs' nonlinearity.
  const double V = b.world().section_x * b.world().section_y;
  EXPECT_NEAR(o.get("stress") * o.get("strain") * V / 2, o.get("potential_energy"), 1e-3 * o.get("potential_energy"));
}

TEST(QuasiStatic, UntilStopsOnSaturationAndThreshold) {
  auto b = build(pulled_lattice(
      "{strain_step: 2.0e-4, max_strain: 1.0, until: [{observable: strain, at_least: 5.5e-4}]}"));
  fracdem::RunResult r;
  const Table t = run_to_csv(b, "until", &r);
  EXPECT_NE(r.stop_reason.find("strain reached"), std::string::npos) << r.stop_reason;
  EXPECT_NEAR(t["strain"].back(), 6.0e-4, 1e-15);
  // intact_bonds never changes here: at load step 3 it has been unchanged for 2 load steps.
  auto c = build(pulled_lattice(
      "{strain_step: 2.0e-4, max_strain: 1.0, until: [{observable: intact_bonds, unchanged_for: 2}]}"));
  const Table tc = run_to_csv(c, "saturate", &r);
  EXPECT_NE(r.stop_reason.find("intact_bonds saturated"), std::string::npos) << r.stop_reason;
  EXPECT_EQ(tc["load_step"].back(), 3.0);
}

TEST(QuasiStatic, RefusesWhatItCannotRun) {
  // An until observable that does not exist: named with the list, before any step.
  std::string e = build_error(pulled_lattice("{strain_step: 1e-4, max_strain: 1e-3, until: [{observable: segmentation_crack, at_least: 1}]}"));
  EXPECT_NE(e.find("quasi_static.until[0].observable: no observable 'segmentation_crack'"), std::string::npos) << e;
  EXPECT_NE(e.find("intact_bonds"), std::string::npos) << e;
  // A ramped displacement cannot be advanced at a constant rate.
  e = build_error(fracdem::test::lattice(6, 3) +
                  "integrator: {type: velocity_verlet, dt: 0.25}\n"
                  "loading:\n"
                  "  - {type: velocity, group: {x_below: 0.75}, v: [0, 0]}\n"
                  "  - {type: displacement, group: {x_above: 4.75}, u: [0.01, 0], ramp_time: 10}\n"
                  "quasi_static: {strain_step: 1e-4, max_strain: 1e-3}\nstop: {}\n");
  EXPECT_NE(e.find("loading[1] (displacement) ramps to a final value"), std::string::npos) << e;
  // No strain to step.
  e = build_error(fracdem::test::lattice(6, 3) + "integrator: {type: velocity_verlet, dt: 0.25}\n"
                  "quasi_static: {strain_step: 1e-4, max_strain: 1e-3}\nstop: {}\n");
  EXPECT_NE(e.find("no strain to step"), std::string::npos) << e;
}

TEST(NamedGroups, SelectByNameAndReportUnknownNames) {
  const std::string ply =
      "fracdem: 1\n"
      "model: {type: transverse_ply, nx: 6, ny: 3, spacing: 1.0, fibre_fraction: 0.6, density: 1.0}\n"
      "bonds: [{type: central_spring, k: 1.0}]\n"
      "integrator: {type: velocity_verlet, dt: 0.1}\n"
      "stop: {max_steps: 1}\n";
  auto b = build(ply + "loading: [{type: velocity, group: {name: rail_top, x_below: 2.0}, v: [0, 0]}]\n");
  const auto& P = b.world().particles;
  std::size_t held = 0;
  for (std::size_t p = 0; p < P.n; ++p)
    if (P.inv_mass_x[p] == 0.0) {
      ++held;
      EXPECT_LT(P.x0[p], 2.0);
      EXPECT_TRUE(P.group[p] & (1u << 2)) << "particle " << p << " is not on the top rail";
    }
  EXPECT_EQ(held, 4u);  // top rail sites c = -1 .. 6 at x = 0.866 c: four below x = 2
  const std::string e = build_error(ply + "loading: [{type: velocity, group: {name: rail}, v: [0, 0]}]\n");
  EXPECT_NE(e.find("loading[0].group.name: the model has no particle group 'rail'; it has: rails, rail_bottom, rail_top, ply, bottom_row, top_row"),
            std::string::npos)
      << e;
}

TEST(FractureFamilies, StrengthFactorScalesTheThresholdOfItsFamilyOnly) {
  // Two springs pulled at the same rate, one per family (bulk and interface of a
  // two-column transverse ply would do, but a plain pair is clearer): a bond of
  // family 'axis' with threshold 0.01 × 2 breaks at strain 0.02.
  const std::string pair =
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: 2, ny: 1, spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: central_spring, family: axis, k: 1.0}]\n"
      "integrator: {type: velocity_verlet, dt: 0.01}\n"
      "loading:\n"
      "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}\n"
      "  - {type: velocity, group: {x_above: 0.5}, v: [1.0e-3, 0]}\n"
      "stop: {max_steps: 100000}\n";
  auto b = build(pair + "fracture: [{type: strain_rotation, family: axis, eps_max: 0.01, strength_factor: 2}]\n");
  while (b.world().broken_count() == 0 && b.world().step < 100000) b.sim->step();
  ASSERT_EQ(b.world().broken_count(), 1u);
  EXPECT_NEAR(b.world().particles.x[1] - 1.0, 0.02, 2e-5);  // within one step of motion (1e-5)
  const std::string e = build_error(pair + "fracture: [{type: strain_rotation, family: bulk, eps_max: 0.01}]\n");
  EXPECT_NE(e.find("fracture[0].family: no bond block takes family 'bulk'; the bond tables' families are: axis"),
            std::string::npos)
      << e;
}

TEST(QuasiStatic, LastLoadStepIsWrittenByEveryOutput) {
  // CSV every load step, VTK every 4: the run ends on load step 5, which the CSV
  // writes as due; the final forced write must still give the VTK its last frame
  // (a crack figure from the last frame would otherwise miss the last breaks),
  // and the CSV must not get the row twice.
  std::string text = pulled_lattice("{strain_step: 2.0e-4, max_strain: 1.0e-3}");
  text.replace(text.find("output: [{type: csv, every: 1}]"), 31,
               "output: [{type: csv, every: 1}, {type: vtk, every: 4}]");
  auto b = build(text);
  const fs::path dir = fs::temp_directory_path() / "fracdem_qs_last_frame";
  const auto r = fracdem::test::run_quiet(b, dir.string());
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  const Table t = read_csv((dir / "observables.csv").string());
  ASSERT_EQ(t.size(), 6u);  // load steps 0..5, once each
  EXPECT_EQ(t["load_step"].back(), 5.0);
  char name[64];
  std::snprintf(name, sizeof name, "bonds_%012lld.vtp", static_cast<long long>(t["step"].back()));
  EXPECT_TRUE(fs::exists(dir / name)) << name;
  std::snprintf(name, sizeof name, "bonds_%012lld.vtp", static_cast<long long>(t["step"][4]));
  EXPECT_TRUE(fs::exists(dir / name)) << name;  // load step 4, due
  std::snprintf(name, sizeof name, "bonds_%012lld.vtp", static_cast<long long>(t["step"][3]));
  EXPECT_FALSE(fs::exists(dir / name)) << name;  // load step 3, not due
}
