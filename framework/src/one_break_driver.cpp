// The exact one-break-at-a-time quasi-static driver (one_break_driver.hpp).

#include "one_break_driver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "build_error.hpp"
#include "simulation.hpp"

namespace fracdem {

namespace {

// Two load factors closer than this (relative) are one: an element whose
// critical load is within it of the current one breaks at the current load
// (rounding of the solve, ~1e-14, must not split an avalanche into events).
constexpr double kSameLoad = 1e-12;

[[noreturn]] void refuse(const Scene& s, const std::string& msg) {
  throw BuildError(Diagnostic{s.quasi_static_where, "quasi_static.method",
                              "one_break solves the linear statics of the bonds exactly and cannot treat this scene: " +
                                  msg}
                       .format());
}

// u(τ) of every prescribed component, read back after applying the loadings at τ.
std::vector<double> prescribed_at(World& w, const PluginSet& plugins, double t) {
  auto& P = w.particles;
  const auto x = P.x, y = P.y, th = P.theta, vx = P.vx, vy = P.vy, om = P.omega;
  for (auto* l : plugins.loadings)
    if (l->prescribes_motion()) l->apply(w, t);
  std::vector<double> u;
  for (std::size_t p = 0; p < P.n; ++p) {
    u.push_back(P.x[p] - P.x0[p]);
    u.push_back(P.y[p] - P.y0[p]);
    if (P.has_rotations) u.push_back(P.theta[p] - P.theta0[p]);
  }
  P.x = x, P.y = y, P.theta = th, P.vx = vx, P.vy = vy, P.omega = om;
  return u;
}

}  // namespace

void check_linear_statics(const Scene& scene, World& world, const PluginSet& plugins, bool need_fracture) {
  if (plugins.contact)
    refuse(scene, scene.contacts()[0].path + " (" + scene.contacts()[0].type +
                      ") is a contact law: contacts open and close, their forces are not linear in the load");
  if (!plugins.walls.empty())
    refuse(scene, scene.walls()[0].path + " (" + scene.walls()[0].type + ") is a wall: its contacts are not linear");
  if (scene.gravity) refuse(scene, "gravity is a body force; one_break solves for prescribed displacements only");
  if (world.particles.has_polygons) refuse(scene, "the particles are polygons; their overlap contacts are not linear");
  for (std::size_t k = 0; k < plugins.loadings.size(); ++k)
    if (plugins.loadings[k]->adds_forces())
      refuse(scene, scene.loading()[k].path + " (" + scene.loading()[k].type +
                        ") applies forces; one_break loads by prescribed displacements (velocity, stretch) only");
  for (std::size_t k = 0; k < plugins.bond_laws.size(); ++k) {
    const BondLaw* law = plugins.bond_laws[k];
    const Block& b = scene.bonds()[k];
    if (law->linear_stiffness_dofs() == 0)
      refuse(scene, b.path + " (" + b.type + ") gives no linear stiffness (BondLaw::linear_stiffness): it is not "
                                             "linear up to breaking, or does not say so");
    if (law->has_history()) refuse(scene, b.path + " (" + b.type + ") keeps history (plasticity, slip)");
    // Linearised about the reference configuration: that must be unstressed.
    const auto& tab = world.bonds[k];
    const auto& P = world.particles;
    for (std::size_t e = 0; e < tab.size(); ++e) {
      const double dx = P.x0[tab.j[e]] - P.x0[tab.i[e]], dy = P.y0[tab.j[e]] - P.y0[tab.i[e]];
      if (std::fabs(std::sqrt(dx * dx + dy * dy) - tab.rest_length[e]) > 1e-9 * tab.rest_length[e]) {
        char buf[160];
        std::snprintf(buf, sizeof buf, " is prestressed: bond %zu has rest length %.9g at distance %.9g", e,
                      tab.rest_length[e], std::sqrt(dx * dx + dy * dy));
        refuse(scene, b.path + " (" + b.type + ")" + buf);
      }
    }
  }
  if (need_fracture) {
    if (plugins.fracture.empty()) refuse(scene, "it has no fracture block: no element would ever break");
    for (std::size_t k = 0; k < plugins.fracture.size(); ++k)
      if (!plugins.fracture[k]->gives_critical_loads())
        refuse(scene, scene.fracture()[k].path + " (" + scene.fracture()[k].type +
                          ") gives no critical load factor (FractureLaw::critical_load)");
  }
  // The prescribed motion must be linear in the load time: u(2τ) = 2 u(τ).
  const auto u1 = prescribed_at(world, plugins, 1.0), u2 = prescribed_at(world, plugins, 2.0);
  double scale = 0;
  for (double v : u1) scale = std::max(scale, std::fabs(v));
  for (std::size_t d = 0; d < u1.size(); ++d)
    if (std::fabs(u2[d] - 2.0 * u1[d]) > 1e-12 * scale + 1e-300)
      refuse(scene, "the loadings' prescribed motion is not proportional to the load time (a ramp, an offset)");
}

OneBreakDriver::OneBreakDriver(const Scene& scene, World& world, PluginSet& plugins, const Measurement& measure,
                               ForceEvaluator& forces, LoadClock& clock, QuasiStaticDriver& qs)
    : scene_(scene), world_(world), plugins_(plugins), measure_(measure), forces_(forces), clock_(clock), qs_(qs) {}

OneBreakDriver::~OneBreakDriver() = default;

void OneBreakDriver::setup() {
  check_linear_statics(scene_, world_, plugins_, true);
  time_per_strain_ = qs_.load_time_per_strain();
  statics_ = std::make_unique<LinearStatics>(world_, plugins_);
}

OneBreakDriver::Critical OneBreakDriver::most_critical(const LinearStatics::Solution& s) const {
  return most_critical_element(world_, plugins_.fracture, std::numeric_limits<double>::infinity(),
                               [&](std::uint32_t t, std::uint32_t b, double& eps, double& pi, double& pj) {
                                 statics_->element_response(world_, plugins_, s.unit, t, b, eps, pi, pj);
                               });
}

// The state at load factor λ: the load clock, the loadings' prescribed
// components, the free ones from the solution, at rest; then the forces, so
// that the observables, the outputs and the break records see this state.
void OneBreakDriver::go_to(const LinearStatics::Solution& s, double lambda) {
  clock_.load_time = lambda * time_per_strain_;
  for (auto* l : plugins_.loadings)
    if (l->prescribes_motion()) l->apply(world_, clock_.load_time);
  statics_->set_state(world_, s, lambda);
  qs_.hold_prescribed();
  forces_.compute();
}

void OneBreakDriver::break_element(const Critical& e) {
  world_.break_bond(e.table, e.bond, e.cause);
  world_.breaks.back().strain = measure_.strain();
}

void OneBreakDriver::run(DriverContext& c) {
  const double max_strain = scene_.quasi_static->number("max_strain");
  auto& st = qs_.state;
  const std::vector<double> up = statics_->prescribed(world_, plugins_, time_per_strain_);
  for (;;) {
    if (!c.may_step()) return;
    const auto t0 = std::chrono::steady_clock::now();
    LinearStatics::Solution s = statics_->solve(world_, plugins_, up);
    Critical e = most_critical(s);
    if (!(e.lambda <= max_strain)) {
      // Nothing more breaks before max_strain: the run ends in the state there.
      go_to(s, max_strain);
      c.result.stop_reason = std::isinf(e.lambda) ? "no intact element can break (one_break)" : "max_strain reached";
      return;
    }
    const double lambda = e.lambda;
    ++st.load_step;
    world_.step = st.load_step;
    st.relax_steps = 1;
    go_to(s, lambda);
    break_element(e);
    // The avalanche: re-solved at the same load after each break, the most
    // overloaded element broken next, until none is past its threshold.
    for (;;) {
      s = statics_->solve(world_, plugins_, up);
      ++st.relax_steps;
      go_to(s, lambda);
      e = most_critical(s);
      if (!(e.lambda <= lambda * (1 + kSameLoad))) break;
      break_element(e);
    }
    st.relaxed = true;
    c.pipeline.updates().seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    c.stops.after_step();
    const auto t_obs = std::chrono::steady_clock::now();
    const Observables& o = c.recorder.record(false, true);
    c.pipeline.observe().seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_obs).count();
    if (c.stops.stops_when_broken_in_two() && measure_.broken_in_two()) {
      c.result.stop_reason = "broken in two";
      return;
    }
    if (const std::string why = qs_.until_reached(o, "events"); !why.empty()) {
      c.result.stop_reason = why;
      return;
    }
    if (c.recorder.checkpoint_due(st.load_step)) c.write_checkpoint();
    if (!c.watcher_continues(st.load_step)) return;
    c.progress.update(world_, [this] { return measure_.strain(); });
  }
}

LinearPositions linear_equilibrium(Simulation& sim, double strain) {
  if (!sim.qs_)
    throw std::runtime_error("linear_equilibrium: the scene has no quasi_static block (its loadings' strain rate)");
  World& w = sim.world_;
  check_linear_statics(sim.scene_, w, sim.plugins_, false);
  const double per_strain = sim.qs_->load_time_per_strain();
  LinearStatics ls(w, sim.plugins_);
  const auto s = ls.solve(w, sim.plugins_, ls.prescribed(w, sim.plugins_, per_strain));
  LinearPositions out;
  const auto& P = w.particles;
  const std::size_t dpp = static_cast<std::size_t>(ls.dofs_per_particle());
  for (std::size_t p = 0; p < P.n; ++p) {
    out.x.push_back(P.x0[p] + strain * s.unit[p * dpp] + s.rest[p * dpp]);
    out.y.push_back(P.y0[p] + strain * s.unit[p * dpp + 1] + s.rest[p * dpp + 1]);
    if (dpp == 3) out.theta.push_back(P.theta0[p] + strain * s.unit[p * dpp + 2] + s.rest[p * dpp + 2]);
  }
  return out;
}

}  // namespace fracdem
