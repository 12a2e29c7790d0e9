// Quasi-static loading driver (docs/scene-format.md "quasi_static"): apply a
// strain increment, relax with the scene's damping until the kinetic energy is
// a small fraction of the potential energy and nothing broke for quiet_steps,
// record, repeat; stop at max_strain or at an `until` condition (saturation,
// full delamination). The loadings and walls see a load clock that advances by
// one increment per load step and stands still while the system relaxes; the
// prescribed components are held at rest meanwhile, so the kinetic energy that
// decides relaxation is the free particles' own.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "run_report.hpp"
#include "simulation.hpp"

namespace fracdem {

namespace {
[[noreturn]] void fail_at(const Scene& s, const std::string& key, const std::string& msg) {
  throw BuildError(Diagnostic{s.quasi_static_where, "quasi_static" + key, msg}.format());
}
}  // namespace

void Simulation::setup_quasi_static() {
  quasi_static_ = true;
  const Params& q = *scene_.quasi_static;
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (walls_[k]->moving())
      fail_at(scene_, "", scene_.walls()[k].path + " moves at a prescribed velocity; a quasi-static run cannot hold a "
                          "moving wall yet (its contact damping would act on that velocity while it stands): give it "
                          "velocity [0, 0] and load through a loading");
  for (std::size_t k = 0; k < loadings_.size(); ++k) {
    const double s = loadings_[k]->steady_from();
    if (s > 0 && std::isfinite(s))
      fail_at(scene_, "", scene_.loading()[k].path + " (" + scene_.loading()[k].type +
                              ") ramps to a final value; the load steps advance every loading at a constant rate: "
                              "use velocity, stretch or force without ramp_time");
  }
  if (strain_loading_ < 0 && lo_load_ < 0)
    fail_at(scene_, "", "no strain to step: the scene needs a stretch loading or two loading groups along measure.axis");
  load_time_per_step_ = q.number("strain_step") / strain_per_load_time();
  // The until conditions name observables: check them now, before any step.
  const auto names = observe().names;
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
                (analyses_.empty() ? " (model observables come from an analyses block)" : ""));
  }
}

// dε/dτ of the loadings, all of which move at constant rates (setup checks).
double Simulation::strain_per_load_time() {
  double rate = 0;
  if (strain_loading_ >= 0) {
    const Loading& l = *loadings_[strain_loading_];
    rate = l.imposed_strain(1.0) - l.imposed_strain(0.0);
  } else {
    // Probe: the groups where they would be at τ = 1, measured, then back at 0.
    auto& P = world_.particles;
    const auto x = P.x, y = P.y;
    load_time_ = 1.0;
    for (auto& l : loadings_)
      if (l->prescribes_motion()) l->apply(world_, 1.0);
    rate = current_strain();
    load_time_ = 0.0;
    P.x = x, P.y = y;
    for (auto& l : loadings_)
      if (l->prescribes_motion()) l->apply(world_, 0.0);
  }
  if (!(std::fabs(rate) > 0) || !std::isfinite(rate))
    fail_at(scene_, ".strain_step", "the loadings do not strain the specimen (the measured strain does not change "
                                    "with the load time): give the stretch a strain_rate or the groups velocities");
  return std::fabs(rate);
}

// Only the members of prescribing loadings can have a prescribed component.
void Simulation::hold_prescribed() {
  auto& P = world_.particles;
  for (auto& l : loadings_) {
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
void Simulation::affine_increment(double from, double to) {
  auto& P = world_.particles;
  if (strain_loading_ >= 0) {
    const int axis = loadings_[strain_loading_]->strain_axis();
    const double c = loadings_[strain_loading_]->strain_center(), f = (1.0 + to) / (1.0 + from);
    auto& pos = axis ? P.y : P.x;
    const auto& im = axis ? P.inv_mass_y : P.inv_mass_x;
    for (std::size_t p = 0; p < P.n; ++p)
      if (im[p] != 0.0) pos[p] = c + f * (pos[p] - c);
    return;
  }
  auto& pos = axis_ ? P.y : P.x;
  const auto& im = axis_ ? P.inv_mass_y : P.inv_mass_x;
  auto mean = [&](const Loading& l) {
    double m = 0;
    for (auto p : l.members()) m += pos[p];
    return m / l.members().size();
  };
  const double lo0 = mean(*loadings_[lo_load_]), hi0 = mean(*loadings_[hi_load_]);
  for (auto& l : loadings_)
    if (l->prescribes_motion()) l->apply(world_, load_clock());
  hold_prescribed();
  const double dlo = mean(*loadings_[lo_load_]) - lo0, dhi = mean(*loadings_[hi_load_]) - hi0;
  const double slope = (dhi - dlo) / (hi0 - lo0);
  for (std::size_t p = 0; p < P.n; ++p)
    if (im[p] != 0.0) pos[p] += dlo + slope * (pos[p] - lo0);
}

// Steps until the load step is relaxed; false when the run must stop (result says why).
bool Simulation::relax(const RunOptions& opts, RunResult& result, ProgressLine& progress) {
  const Params& q = *scene_.quasi_static;
  const double ratio = q.number("kinetic_energy_ratio");
  const std::int64_t quiet = q.integer("quiet_steps"), max_relax = q.integer("max_relax_steps"),
                     every = q.integer("check_every");
  const std::int64_t max_steps = scene_.stop.has("max_steps") ? scene_.stop.integer("max_steps") : -1;
  const double max_time = scene_.stop.has("max_time") ? scene_.stop.number("max_time") : -1;
  // A relaxation resumed from a checkpoint goes on with its counters.
  if (!in_relax_) {
    relax_breaks_ = world_.broken_count();
    relax_since_break_ = 0;
    relax_steps_ = 0;
    relaxed_ = false;
    in_relax_ = true;
  }
  std::size_t& breaks = relax_breaks_;
  std::int64_t& since_break = relax_since_break_;
  for (;;) {
    if (max_steps >= 0 && world_.step >= max_steps) { result.stop_reason = "max_steps reached"; return false; }
    if (max_time > 0 && world_.time >= max_time - 0.5 * world_.dt) { result.stop_reason = "max_time reached"; return false; }
    if (opts.interrupt && opts.interrupt->load()) {
      write_checkpoint();  // mid-relaxation: the restart resumes it
      result.status = RunStatus::Interrupted;
      result.stop_reason = "interrupted by a signal";
      return false;
    }
    step(opts.profile);
    const auto tu = std::chrono::steady_clock::now();
    ++relax_steps_;
    if (world_.step % 16 == 0) check_finite();
    if (world_.broken_count() != breaks) breaks = world_.broken_count(), since_break = 0;
    else ++since_break;
    bool done = false;
    if (relax_steps_ >= quiet && since_break >= quiet && relax_steps_ % every == 0) {
      const double ke = kinetic_energy(), ep = potential_energy();
      done = relaxed_ = ke <= ratio * ep || ke == 0.0;
    }
    done = done || relax_steps_ >= max_relax;  // then recorded as not relaxed
    updates_stage_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tu).count();
    if (done) {
      in_relax_ = false;
      return true;
    }
    progress.update(world_, [this] { return current_strain(); });
  }
}

std::string Simulation::until_reached(const Observables& o) {
  const auto& until = scene_.quasi_static->list("until");
  if (until_history_.size() != until.size()) until_history_.assign(until.size(), {});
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
    // unchanged_for N load steps, once nonzero: the last N + 1 values agree.
    auto& h = until_history_[k];
    const std::size_t n = static_cast<std::size_t>(u.integer("unchanged_for"));
    h.push_back(v);
    if (h.size() > n + 1) h.erase(h.begin());
    bool same = h.size() == n + 1 && v != 0.0;
    for (double x : h) same = same && x == v;
    if (same) {
      std::snprintf(buf, sizeof buf, "%s saturated at %.6g (unchanged for %zu load steps)", name.c_str(), v, n);
      return buf;
    }
  }
  return "";
}

void Simulation::run_quasi_static(const RunOptions& opts, RunResult& result, ProgressLine& progress,
                                  const std::function<const Observables&(bool)>& record) {
  const Params& q = *scene_.quasi_static;
  const double step_strain = q.number("strain_step"), max_strain = q.number("max_strain");
  const bool affine = q.boolean("affine");
  const bool stop_in_two = scene_.stop.boolean("broken_in_two");
  for (;;) {
    // A run restarted in the middle of a load step resumes its relaxation.
    if (!in_relax_) {
      const double from = step_strain * static_cast<double>(load_step_);
      const double to = step_strain * static_cast<double>(load_step_ + 1);
      if (to > max_strain * (1 + 1e-12)) { result.stop_reason = "max_strain reached"; return; }
      const double t_from = load_time_;
      ++load_step_;
      load_time_ = load_time_per_step_ * static_cast<double>(load_step_);
      if (affine && strain_loading_ >= 0) {
        // The imposed strains themselves: negative for a compressive stretch.
        const Loading& l = *loadings_[strain_loading_];
        affine_increment(l.imposed_strain(t_from), l.imposed_strain(load_time_));
      } else if (affine) {
        affine_increment(from, to);  // interpolates the groups' own increments; from/to unused
      }
    }
    if (!relax(opts, result, progress)) return;
    if (!relaxed_) {
      ++unrelaxed_steps_;
      if (unrelaxed_steps_ == 1)
        std::fprintf(stderr, "%s: warning: quasi_static: load step %lld did not relax within max_relax_steps = %lld "
                             "(recorded with relaxed = 0); raise max_relax_steps or the damping\n",
                     scene_.file.c_str(), static_cast<long long>(load_step_),
                     static_cast<long long>(q.integer("max_relax_steps")));
    }
    const auto t_obs = std::chrono::steady_clock::now();
    const Observables& o = record(false);
    observe_stage_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_obs).count();
    if (stop_in_two && broken_in_two()) { result.stop_reason = "broken in two"; return; }
    const std::string why = until_reached(o);
    if (!why.empty()) { result.stop_reason = why; return; }
    if (checkpoint_every_ > 0 && load_step_ % checkpoint_every_ == 0) write_checkpoint();
  }
}

}  // namespace fracdem
