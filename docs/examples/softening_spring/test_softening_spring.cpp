// Tests of the softening spring with the installed test kit (fracdem/testing.hpp):
// the bilinear envelope on a single spring, the same run on one and two
// threads, a seamless restart from a checkpoint (and the restart check failing
// for the version without save() and restore()), and its reference case.
#include <string>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

constexpr double kPeak = 0.01, kFail = 0.03;

// One spring, its left end held, its right end pulled at 1e-3 per unit time:
// the strain after n steps of 0.1 is ε = 1e-4 n, monotonically rising.
const std::string kPair = ft::lattice_scene(2, 1, R"(bonds: [{type: softening_spring, k: 1.0, eps_peak: 0.01, eps_fail: 0.03}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}
  - {type: velocity, group: {x_above: 0.5}, v: [1.0e-3, 0]}
)");

// A 12 x 6 lattice pulled apart fast: springs pass the peak within 30 steps and
// fail from about step 80 on.
std::string pulled(const std::string& law) {
  return ft::lattice_scene(12, 6, "bonds: [{type: " + law + R"(, k: 1.0, eps_peak: 0.01, eps_fail: 0.03}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [-0.02, 0], dofs: x}
  - {type: velocity, group: {x_above: 10.75}, v: [0.02, 0], dofs: x}
damping: {type: viscous, gamma: 0.05}
output: [{type: csv, every: 10}]
)");
}

}  // namespace

// F = k l0 ε up to eps_peak, then k l0 eps_peak (eps_fail − ε)/(eps_fail − eps_peak)
// while the strain rises; the spring ends when ε reaches eps_fail.
TEST(SofteningSpring, FollowsTheBilinearEnvelopeAndBreaksAtEpsFail) {
  fracdem::Session s = ft::prepared(kPair);
  int broke_at = 0;
  for (int n = 1; n <= 320 && !broke_at; ++n) {
    s.step();
    const fracdem::BondTable& t = s.bond_tables()[0];
    const double eps = t.strain[0];
    EXPECT_NEAR(eps, 1e-4 * n, 1e-12);
    if (t.broken[0]) {
      broke_at = n;
      EXPECT_GE(eps, kFail - 1e-12);
      continue;
    }
    const double envelope = eps <= kPeak ? eps : kPeak * (kFail - eps) / (kFail - kPeak);
    EXPECT_NEAR(t.axial_force[0], envelope, 1e-12) << "step " << n << ", strain " << eps;
  }
  EXPECT_GE(broke_at, 300);
  EXPECT_LE(broke_at, 301);
  ASSERT_EQ(s.breaks().size(), 1u);
  EXPECT_EQ(s.breaks()[0].step, broke_at);
}

TEST(SofteningSpring, SameOnOneAndTwoThreads) { ft::expect_thread_independent(pulled("softening_spring"), 120); }

TEST(SofteningSpring, RestartFromACheckpointIsSeamless) {
  ft::expect_restart_identical(pulled("softening_spring"), 120, 50);
}

// The law without save() and restore() restarts from undamaged springs: the
// kit's restart check must say so (and it does from the first step after the
// restart on). keep_failed = false: no folders left behind by a failure we want.
TEST(SofteningSpring, WithoutSaveAndRestoreTheRestartCheckFails) {
  ft::CheckOptions o;
  o.keep_failed = false;
  const auto found = ft::failures_of(
      [&] { ft::expect_restart_identical(pulled("softening_spring_without_checkpoint"), 120, 50, o); });
  ASSERT_FALSE(found.empty());
  EXPECT_NE(found.front().find("uninterrupted against restarted at step 50"), std::string::npos) << found.front();
}

FRACDEM_REFERENCE_CASES(SofteningSpringReference, FRACDEM_TEST_SOURCE_DIR "/reference");
