// Tests of the delayed-rupture rule with the installed test kit: the lifetime
// under a constant strain against t_f = τ / (ε/ε_c − 1), no break below ε_c,
// threads, restart and its reference case.
#include <string>

#include "fracdem/testing.hpp"

namespace ft = fracdem::testing;

namespace {

constexpr double kEpsC = 0.01, kTau = 1.0, kDt = 0.01;

// One spring held at the strain `eps` from the first step on (its right end
// displaced by eps within one step of 0.01), the rule watching it.
std::string held(double eps) {
  return ft::lattice_scene(2, 1, "bonds: [{type: central_spring, k: 1.0}]\n"
                                 "fracture: [{type: delayed_rupture, eps_c: 0.01, tau: 1.0}]\n"
                                 "integrator: {type: velocity_verlet, dt: 0.01}\n"
                                 "loading:\n"
                                 "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0]}\n"
                                 "  - {type: displacement, group: {x_above: 0.5}, u: [" + std::to_string(eps) +
                                 ", 0], ramp_time: 0.01}\n");
}

}  // namespace

// D grows by Δt (ε/ε_c − 1)/τ per step from the first one: the bond breaks at
// t_f, or one step later when the sum of the increments rounds just below 1.
TEST(DelayedRupture, LastsTauOverTheRelativeOverstrain) {
  for (double eps : {0.015, 0.02, 0.03}) {
    fracdem::Session s = ft::prepared(held(eps));
    const double t_f = kTau / (eps / kEpsC - 1);
    s.step_until([](const fracdem::Session& x) { return !x.breaks().empty(); }, 1000);
    ASSERT_EQ(s.breaks().size(), 1u) << "strain " << eps;
    EXPECT_GE(s.breaks()[0].time, t_f - 1e-9) << "strain " << eps;
    EXPECT_LE(s.breaks()[0].time, t_f + kDt + 1e-9) << "strain " << eps;
  }
}

TEST(DelayedRupture, NeverBreaksBelowTheThreshold) {
  fracdem::Session s = ft::prepared(held(0.0099));
  s.step(2000);
  EXPECT_TRUE(s.breaks().empty());
}

namespace {
// A 10 x 5 lattice pulled apart: strains pass ε_c near step 11, bonds break from about step 80 on.
const std::string kPulled = ft::lattice_scene(10, 5, R"(bonds: [{type: central_spring, k: 1.0}]
fracture: [{type: delayed_rupture, eps_c: 0.005, tau: 20.0}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [-0.02, 0], dofs: x}
  - {type: velocity, group: {x_above: 8.75}, v: [0.02, 0], dofs: x}
damping: {type: viscous, gamma: 0.05}
output: [{type: csv, every: 10}]
)");
}  // namespace

TEST(DelayedRupture, SameOnOneAndTwoThreads) { ft::expect_thread_independent(kPulled, 150); }
TEST(DelayedRupture, RestartFromACheckpointIsSeamless) { ft::expect_restart_identical(kPulled, 150, 50); }

FRACDEM_REFERENCE_CASES(DelayedRuptureReference, FRACDEM_TEST_SOURCE_DIR "/reference");
