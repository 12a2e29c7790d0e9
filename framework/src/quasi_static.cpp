// The quasi-static driver (quasi_static.hpp): set-up checks, load steps,
// relaxation, the until conditions.

#include "quasi_static.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "build_error.hpp"
#include "critical_element.hpp"

namespace fracdem {

QuasiStaticDriver::QuasiStaticDriver(const Scene& scene, World& world, PluginSet& plugins, const Measurement& measure,
                                     const ForceEvaluator& forces, LoadClock& clock)
    : scene_(scene), world_(world), plugins_(plugins), measure_(measure), forces_(forces), clock_(clock) {
  const Params& q = *scene_.quasi_static;
  fire_ = relaxes_by_fire(q);
  proportional_ = q.has("predictor") && q.string("predictor") == "proportional";
  if (fire_) fire_params_ = FireParams::from(q), fire_tolerance_ = q.has("force_tolerance") ? q.number("force_tolerance") : 1e-6;
}

namespace {
[[noreturn]] void fail_at(const Scene& s, const std::string& key, const std::string& msg) {
  throw BuildError(Diagnostic{s.quasi_static_where, "quasi_static" + key, msg}.format());
}
}  // namespace

void QuasiStaticDriver::setup(const std::vector<std::string>& names) {
  const Params& q = *scene_.quasi_static;
  for (std::size_t k = 0; k < plugins_.walls.size(); ++k)
    if (plugins_.walls[k]->moving())
      fail_at(scene_, "", scene_.walls()[k].path + " moves at a prescribed velocity; a quasi-static run cannot hold a "
                          "moving wall yet (its contact damping would act on that velocity while it stands): give it "
                          "velocity [0, 0] and load through a loading");
  for (std::size_t k = 0; k < plugins_.loadings.size(); ++k) {
    const double s = plugins_.loadings[k]->steady_from();
    if (s > 0 && std::isfinite(s))
      fail_at(scene_, "", scene_.loading()[k].path + " (" + scene_.loading()[k].type +
                              ") ramps to a final value; the load steps advance every loading at a constant rate: "
                              "use velocity, stretch or force without ramp_time");
  }
  if (fire_) {
    // FIRE changes Δt between steps and mixes the velocities: an integrator
    // with no memory of earlier steps (velocity Verlet) takes that as it comes.
    const std::string& integ = scene_.integrator().type;
    if (integ != "velocity_verlet")
      fail_at(scene_, ".relaxation",
              "fire moves with the velocity_verlet integrator (its step keeps nothing from the steps before, so FIRE "
              "may change the time step and the velocities between steps); this scene integrates with '" + integ + "'");
    if (fire_params_.dt_min > 1.0 || fire_params_.dt_max < 1.0)
      fail_at(scene_, ".fire_dt_min", "fire_dt_min <= 1 <= fire_dt_max is expected (factors of the integrator's dt); "
                                      "found " + std::to_string(fire_params_.dt_min) + " and " +
                                      std::to_string(fire_params_.dt_max));
  }
  dt0_ = plugins_.integrator->initial_dt();
  // FIRE's rounds of breaks (break_at_equilibrium): most_critical where every
  // fracture law gives critical loads, unless the scene says otherwise.
  bool critical_loads = !plugins_.fracture.empty();
  for (std::size_t k = 0; k < plugins_.fracture.size(); ++k) {
    if (plugins_.fracture[k]->gives_critical_loads()) continue;
    critical_loads = false;
    if (fire_ && q.has("avalanche") && q.string("avalanche") == "most_critical")
      fail_at(scene_, ".avalanche", "most_critical needs the critical load factor of every element, and " +
                                        scene_.fracture()[k].path + " (" + scene_.fracture()[k].type +
                                        ") gives none (FractureLaw::critical_load): use all_overloaded");
  }
  most_critical_ = fire_ && critical_loads && !(q.has("avalanche") && q.string("avalanche") == "all_overloaded");
  if (measure_.strain_loading() < 0 && measure_.low_group() < 0)
    fail_at(scene_, "", "no strain to step: the scene needs a stretch loading or two loading groups along measure.axis");
  // strain_step has no schema requirement: one_break steps by events and does without it.
  if (!steps_by_one_break(q) && !q.has("strain_step"))
    fail_at(scene_, ".strain_step", "the strain increment of each load step is required (only method one_break, which "
                                    "steps from break to break, does without it)");
  const double rate = strain_per_load_time();
  load_time_per_strain_ = 1.0 / rate;
  if (q.has("strain_step")) load_time_per_step_ = q.number("strain_step") / rate;
  // The until conditions name observables: check them now, before any step.
  const auto& until = q.list("until");
  for (std::size_t k = 0; k < until.size(); ++k) {
    const std::string name = until[k].string("observable");
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    const std::string near = nearest_name(name, names);
    fail_at(scene_, ".until[" + std::to_string(k) + "].observable",
            "no observable '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                "; the observables are: " + all +
                (plugins_.analyses.empty() ? " (model observables come from an analyses block)" : ""));
  }
}

// dε/dτ of the loadings, all of which move at constant rates (setup checks).
double QuasiStaticDriver::strain_per_load_time() {
  double rate = 0;
  if (measure_.strain_loading() >= 0) {
    const Loading& l = *plugins_.loadings[measure_.strain_loading()];
    rate = l.imposed_strain(1.0) - l.imposed_strain(0.0);
  } else {
    // Probe: the groups where they would be at τ = 1, measured, then back at 0.
    auto& P = world_.particles;
    const auto x = P.x, y = P.y;
    clock_.load_time = 1.0;
    for (auto& l : plugins_.loadings)
      if (l->prescribes_motion()) l->apply(world_, 1.0);
    rate = measure_.strain();
    clock_.load_time = 0.0;
    P.x = x, P.y = y;
    for (auto& l : plugins_.loadings)
      if (l->prescribes_motion()) l->apply(world_, 0.0);
  }
  if (!(std::fabs(rate) > 0) || !std::isfinite(rate))
    fail_at(scene_, ".strain_step", "the loadings do not strain the specimen (the measured strain does not change "
                                    "with the load time): give the stretch a strain_rate or the groups velocities");
  return std::fabs(rate);
}

// Only the members of prescribing loadings can have a prescribed component.
void QuasiStaticDriver::hold_prescribed() {
  auto& P = world_.particles;
  for (auto& l : plugins_.loadings) {
    if (!l->prescribes_motion()) continue;
    for (auto p : l->members()) {
      if (P.inv_mass_x[p] == 0.0) P.vx[p] = 0.0;
      if (P.inv_mass_y[p] == 0.0) P.vy[p] = 0.0;
      if (P.has_rotations && P.inv_inertia[p] == 0.0) P.omega[p] = 0.0;
    }
  }
}

// Every free particle follows the homogeneous strain increment along the axis:
// about the centre the loading stretches about, or, with two loading groups,
// interpolating between the groups' own increments (they may move at
// different rates). The prescribed particles are put at the new load time here
// too (the step's boundary stage would do the same).
void QuasiStaticDriver::affine_increment(double from, double to) {
  auto& P = world_.particles;
  if (measure_.strain_loading() >= 0) {
    const int axis = plugins_.loadings[measure_.strain_loading()]->strain_axis();
    const double c = plugins_.loadings[measure_.strain_loading()]->strain_center(), f = (1.0 + to) / (1.0 + from);
    auto& pos = axis ? P.y : P.x;
    const auto& im = axis ? P.inv_mass_y : P.inv_mass_x;
    for (std::size_t p = 0; p < P.n; ++p)
      if (im[p] != 0.0) pos[p] = c + f * (pos[p] - c);
    return;
  }
  auto& pos = measure_.axis() ? P.y : P.x;
  const auto& im = measure_.axis() ? P.inv_mass_y : P.inv_mass_x;
  auto mean = [&](const Loading& l) {
    double m = 0;
    for (auto p : l.members()) m += pos[p];
    return m / l.members().size();
  };
  const double lo0 = mean(*plugins_.loadings[measure_.low_group()]), hi0 = mean(*plugins_.loadings[measure_.high_group()]);
  for (auto& l : plugins_.loadings)
    if (l->prescribes_motion()) l->apply(world_, clock_.now());
  hold_prescribed();
  const double dlo = mean(*plugins_.loadings[measure_.low_group()]) - lo0, dhi = mean(*plugins_.loadings[measure_.high_group()]) - hi0;
  const double slope = (dhi - dlo) / (hi0 - lo0);
  for (std::size_t p = 0; p < P.n; ++p)
    if (im[p] != 0.0) pos[p] += dlo + slope * (pos[p] - lo0);
}

// The proportional predictor (docs/physics.md "The proportional predictor"):
// every free displacement and rotation from the reference configuration is
// scaled by the ratio of the new load time to the last. All loadings move at
// constant rates from zero load (setup checks), so a structure that responds
// linearly with its present bonds has its new equilibrium exactly there,
// whatever broke before; the relaxation is left with what the new load breaks
// and with the geometric and contact nonlinearity. The prescribed components
// are put at the new load time too.
void QuasiStaticDriver::proportional_increment(double ratio) {
  auto& P = world_.particles;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (P.inv_mass_x[p] != 0.0) P.x[p] = P.x0[p] + ratio * (P.x[p] - P.x0[p]);
    if (P.inv_mass_y[p] != 0.0) P.y[p] = P.y0[p] + ratio * (P.y[p] - P.y0[p]);
    if (P.has_rotations && P.inv_inertia[p] != 0.0) P.theta[p] = P.theta0[p] + ratio * (P.theta[p] - P.theta0[p]);
  }
  for (auto& l : plugins_.loadings)
    if (l->prescribes_motion()) l->apply(world_, clock_.now());
  hold_prescribed();
}

// Steps until the load step is relaxed; false when the run must stop (result says why).
bool QuasiStaticDriver::relax(DriverContext& c) {
  const Params& q = *scene_.quasi_static;
  const double ratio = q.number("kinetic_energy_ratio");
  const std::int64_t quiet = q.integer("quiet_steps"), max_relax = q.integer("max_relax_steps"),
                     every = q.integer("check_every");
  // A relaxation resumed from a checkpoint goes on with its counters.
  if (!state.in_relax) {
    state.relax_breaks = world_.broken_count();
    state.relax_since_break = 0;
    state.relax_steps = 0;
    state.relaxed = false;
    state.in_relax = true;
    if (fire_) fire_start(state.fire, fire_params_, dt0_);
  }
  if (fire_) {
    // Half velocity Verlet's stability limit 2/ω_max: FIRE drives the stiff
    // modes too, and at ω Δt near 2 they would ring instead of settling.
    fire_params_.dt_cap = mode_ && mode_->omega_max > 0 ? 1.0 / mode_->omega_max : 0.0;
  }
  std::size_t& breaks = state.relax_breaks;
  std::int64_t& since_break = state.relax_since_break;
  // FIRE breaks bonds and commits history (slip) only at equilibrium
  // (docs/physics.md "Breaks during relaxation"): its path is no motion of the
  // material, and a bond it overstrains on the way must not break or slip.
  c.pipeline.suspend_irreversible(fire_);
  for (;;) {
    if (!c.may_step()) return false;  // an interrupt mid-relaxation: the restart resumes it
    if (fire_) c.pipeline.set_dt(state.fire.dt);
    c.pipeline.step(c.opts.profile);
    if (fire_) fire_after_step(world_, state.fire, fire_params_, dt0_);
    const auto tu = std::chrono::steady_clock::now();
    ++state.relax_steps;
    bool done = false;
    if (fire_) {
      // At equilibrium, one round of the history laws and the fracture
      // criterion: nothing ends or breaks, and the load step is relaxed;
      // something does, and FIRE starts again from rest on the changed structure.
      const bool last = state.relax_steps >= max_relax;
      if ((state.relax_steps % every == 0 && relaxed_now()) || last) {
        if (break_at_equilibrium(c.pipeline) == 0) {
          done = true;
          state.relaxed = !last || relaxed_now();
        } else {
          restart_fire();
          done = last;  // recorded unrelaxed, with the breaks of its last round
        }
      }
      c.stops.after_step();
    } else {
      c.stops.after_step();
      if (world_.broken_count() != breaks) breaks = world_.broken_count(), since_break = 0;
      else ++since_break;
      if (state.relax_steps >= quiet && since_break >= quiet && state.relax_steps % every == 0) {
        const double ke = measure_.kinetic_energy(), ep = forces_.potential_energy();
        done = state.relaxed = ke <= ratio * ep || ke == 0.0;
      }
      done = done || state.relax_steps >= max_relax;  // then recorded as not relaxed
    }
    c.pipeline.updates().seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tu).count();
    if (done) {
      state.in_relax = false;
      c.pipeline.suspend_irreversible(false);
      if (fire_) c.pipeline.set_dt(dt0_);  // the scene's Δt again, for the record and the next load step
      return true;
    }
    c.progress.update(world_, [this] { return measure_.strain(); });
  }
}

// One round at equilibrium: the history laws commit (and may end bonds), then
// the fracture criterion. Where every fracture law gives the critical load
// factor of an element (FractureLaw::critical_load: the factor λ* on its
// present strain and end rotations at which check() would break it), only
// the most overloaded element (smallest λ* < 1) breaks, as one_break breaks
// an avalanche: the others may be relieved by its break. Otherwise every
// element past its threshold breaks in this round. The number ended or broken.
std::size_t QuasiStaticDriver::break_at_equilibrium(Pipeline& pipeline) {
  const std::size_t ended = pipeline.commit_bond_history();
  if (!most_critical_) return ended + pipeline.check_fracture();
  // Overloaded: λ* < 1 on the present strain and end rotations.
  const CriticalElement e = most_critical_element(
      world_, plugins_.fracture, 1.0, [this](std::uint32_t t, std::uint32_t b, double& eps, double& pi, double& pj) {
        const BondTable& tab = world_.bonds[t];
        const bool rot = !tab.phi_i.empty();
        eps = tab.strain[b], pi = rot ? tab.phi_i[b] : 0.0, pj = rot ? tab.phi_j[b] : 0.0;
      });
  if (e.lambda >= 1.0) return ended;
  world_.break_bond(e.table, e.bond, e.cause);
  pipeline.stamp_breaks();
  return ended + 1;
}

// After a round of breaks: the minimisation anew, from rest (FIRE's start).
void QuasiStaticDriver::restart_fire() {
  auto& P = world_.particles;
  std::fill(P.vx.begin(), P.vx.end(), 0.0);
  std::fill(P.vy.begin(), P.vy.end(), 0.0);
  if (P.has_rotations) std::fill(P.omega.begin(), P.omega.end(), 0.0);
  fire_start(state.fire, fire_params_, dt0_);
}

// FIRE: relaxed when the largest out-of-balance force or moment on a free
// component (damping excluded) is at most force_tolerance times the force
// scale. A floppy mode left by a break (a hinge) carries no force, so it does
// not hold the load step up as the energy ratio would.
bool QuasiStaticDriver::relaxed_now() {
  return forces_.residual() <= fire_tolerance_ * force_scale();
}

// The largest axial force of an intact bond now, or earlier in the run if that
// was larger: the load the structure carries, or carried before it broke in
// two (its halves carry nothing then, and a tolerance relative to nothing
// would ask for forces below round-off). 1 (an absolute tolerance) when no
// bond has carried any.
double QuasiStaticDriver::force_scale() {
  double s = 0;
  for (const auto& t : world_.bonds)
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) s = std::max(s, std::fabs(t.axial_force[b]));
  state.fire.peak_force = std::max(state.fire.peak_force, s);
  return state.fire.peak_force > 0 ? state.fire.peak_force : 1.0;
}

bool steps_by_one_break(const Params& q) { return q.has("method") && q.string("method") == "one_break"; }

std::string QuasiStaticDriver::until_reached(const Observables& o, const char* rows) {
  const auto& until = scene_.quasi_static->list("until");
  if (state.until_history.size() != until.size()) state.until_history.assign(until.size(), {});
  for (std::size_t k = 0; k < until.size(); ++k) {
    const Params& u = until[k];
    const std::string name = u.string("observable");
    std::size_t col = 0;
    while (col < o.names.size() && o.names[col] != name) ++col;  // present: checked at set-up
    const double v = o.values[col];
    char buf[200];
    if (u.has("at_least")) {
      if (v >= u.number("at_least")) {
        std::snprintf(buf, sizeof buf, "%s reached %.6g (until: at_least %.6g)", name.c_str(), v, u.number("at_least"));
        return buf;
      }
      continue;
    }
    // unchanged_for N rows, once nonzero: the last N + 1 values agree.
    auto& h = state.until_history[k];
    const std::size_t n = static_cast<std::size_t>(u.integer("unchanged_for"));
    h.push_back(v);
    if (h.size() > n + 1) h.erase(h.begin());
    bool same = h.size() == n + 1 && v != 0.0;
    for (double x : h) same = same && x == v;
    if (same) {
      std::snprintf(buf, sizeof buf, "%s saturated at %.6g (unchanged for %zu %s)", name.c_str(), v, n, rows);
      return buf;
    }
  }
  return "";
}

void QuasiStaticDriver::run(DriverContext& c) {
  const Params& q = *scene_.quasi_static;
  const double step_strain = q.number("strain_step"), max_strain = q.number("max_strain");
  const bool affine = q.boolean("affine");
  for (;;) {
    // A run restarted in the middle of a load step resumes its relaxation.
    if (!state.in_relax) {
      const double from = step_strain * static_cast<double>(state.load_step);
      const double to = step_strain * static_cast<double>(state.load_step + 1);
      if (to > max_strain * (1 + 1e-12)) {
        c.result.stop_reason = "max_strain reached";
        return;
      }
      const double t_from = clock_.load_time;
      ++state.load_step;
      clock_.load_time = load_time_per_step_ * static_cast<double>(state.load_step);
      if (proportional_ && t_from > 0) {
        proportional_increment(clock_.load_time / t_from);  // the first load step: affine or nothing
      } else if (affine && measure_.strain_loading() >= 0) {
        // The imposed strains themselves: negative for a compressive stretch.
        const Loading& l = *plugins_.loadings[measure_.strain_loading()];
        affine_increment(l.imposed_strain(t_from), l.imposed_strain(clock_.load_time));
      } else if (affine) {
        affine_increment(from, to);  // interpolates the groups' own increments; from/to unused
      }
    }
    if (!relax(c)) return;
    if (!state.relaxed) {
      ++state.unrelaxed_steps;
      if (state.unrelaxed_steps == 1)
        c.progress.warn(scene_.file + ": warning: quasi_static: load step " + std::to_string(state.load_step) +
                        " did not relax within max_relax_steps = " + std::to_string(q.integer("max_relax_steps")) +
                        " (recorded with relaxed = 0); raise max_relax_steps or the damping");
    }
    const auto t_obs = std::chrono::steady_clock::now();
    // Every load step is observed (its stop conditions need the analyses); the
    // outputs that are due write it.
    const Observables& o = c.recorder.record(false, true);
    c.pipeline.observe().seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_obs).count();
    if (c.stops.stops_when_broken_in_two() && measure_.broken_in_two()) {
      c.result.stop_reason = "broken in two";
      return;
    }
    if (const std::string why = until_reached(o); !why.empty()) {
      c.result.stop_reason = why;
      return;
    }
    if (c.recorder.checkpoint_due(state.load_step)) c.write_checkpoint();
    if (!c.watcher_continues(state.load_step)) return;
  }
}

}  // namespace fracdem
