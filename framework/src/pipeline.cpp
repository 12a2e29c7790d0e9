#include "pipeline.hpp"

#include <chrono>
#include <cmath>

namespace fracdem {

Pipeline::Pipeline(const Scene& scene, World& world, PluginSet& plugins, ForceEvaluator& forces,
                   BroadPhase* broad_phase, const LoadClock& clock, std::function<void()> after_boundary,
                   bool bond_energies)
    : world_(world),
      plugins_(plugins),
      forces_(forces),
      broad_phase_(broad_phase),
      clock_(clock),
      after_boundary_(std::move(after_boundary)) {
  const auto& integ = scene.integrator();
  stages_.push_back({"II predictor", plugin_label(integ), [this] { plugins_.integrator->predict(world_); }});
  std::string moving;
  for (std::size_t k = 0; k < plugins_.loadings.size(); ++k)
    if (plugins_.loadings[k]->prescribes_motion()) moving += (moving.empty() ? "" : ", ") + scene.loading()[k].type;
  if (!moving.empty())
    stages_.push_back({"II.4 boundary conditions", moving, [this] { apply_boundary_conditions(); }});
  // Table 1's neighbour update (VI.2) runs here, on the positions the forces will
  // see: checked after the corrector, a pair could approach by 2|v|Δt unseen.
  if (plugins_.contact)
    stages_.push_back({"II.5 neighbors", "broad phase: cell grid, Verlet skin " + std::to_string(broad_phase_->skin()),
                       [this] {
                         update_neighbors(force_neighbors_);  // forced after a rejected step
                         force_neighbors_ = false;
                       }});
  stages_.push_back({"III forces", forces_.describe(), [this] { forces_.compute(); }});
  corrector_ = stages_.size();
  stages_.push_back({"IV corrector", plugin_label(integ), [this] { plugins_.integrator->correct(world_); }});
  std::string history;
  for (std::size_t l = 0; l < plugins_.bond_laws.size(); ++l)
    if (plugins_.bond_laws[l]->has_history()) history += (history.empty() ? "" : ", ") + plugin_label(scene.bonds()[l]);
  if (!history.empty()) history_ = stages_.size(), stages_.push_back({"V bond history", history, [this] { commit_bond_history(); }});
  if (bond_energies) {
    std::string laws;
    for (auto& b : scene.bonds()) laws += (laws.empty() ? "" : ", ") + plugin_label(b);
    stages_.push_back({"V bond energies", laws, [this] { evaluate_bond_energies(); }});
  }
  if (!plugins_.fracture.empty()) {
    std::string d;
    for (auto& b : scene.fracture()) d += (d.empty() ? "" : ", ") + plugin_label(b);
    fracture_ = stages_.size();
    stages_.push_back({"V fracture criterion", d, [this] { check_fracture(); }});
  }
  // Run by the drivers between steps (stop conditions, outputs); listed and timed here.
  updates_ = stages_.size();
  stages_.push_back({"VI updates", "", {}});
  observe_ = stages_.size();
  stages_.push_back({"VII observe", "", {}});
}

void Pipeline::apply_boundary_conditions() {
  const double t = clock_.now();
  for (auto* l : plugins_.loadings)
    if (l->prescribes_motion()) l->apply(world_, t);
  if (after_boundary_) after_boundary_();
}

void Pipeline::update_neighbors(bool force) {
  if (broad_phase_) broad_phase_->update(world_, world_.contacts, world_.particles.has_rotations, force);
}

std::size_t Pipeline::commit_bond_history() {
  std::size_t n = 0;
  const auto& laws = plugins_.bond_laws;
  for (std::size_t l = 0; l < laws.size(); ++l)
    if (laws[l]->has_history()) n += laws[l]->commit(world_, static_cast<std::uint32_t>(l));
  return n;
}

void Pipeline::evaluate_bond_energies() {
  const auto& laws = plugins_.bond_laws;
  for (std::size_t l = 0; l < laws.size(); ++l) {
    BondTable& t = world_.bonds[l];
    laws[l]->bond_energies(world_.particles, t, t.energy.data());
  }
}

std::size_t Pipeline::check_fracture() {
  std::size_t n = 0;
  for (auto* f : plugins_.fracture) n += f->check(world_);
  stamp_breaks();
  return n;
}

// The specimen's strain at the step of each new break (BreakEvent::strain):
// the breaks still NaN are the trailing ones, recorded since the last stamp.
// Measured once per step with breaks, not once per break.
void Pipeline::stamp_breaks() {
  auto& br = world_.breaks;
  if (br.empty() || !std::isnan(br.back().strain)) return;
  const double e = break_strain_ ? break_strain_() : 0.0;
  for (std::size_t k = br.size(); k-- > 0 && std::isnan(br[k].strain);) br[k].strain = e;
}

// time = origin + (step − origin step) · Δt (World::time_origin): exact
// multiples of a fixed Δt instead of a running sum.
void Pipeline::advance_clock() {
  ++world_.step;
  world_.time = world_.time_origin + static_cast<double>(world_.step - world_.step_origin) * world_.dt;
}

void Pipeline::set_dt(double dt) {
  if (dt == world_.dt) return;
  world_.time_origin = world_.time;
  world_.step_origin = world_.step;
  world_.dt = dt;
}

void Pipeline::step(bool timed) {
  using Clock = std::chrono::steady_clock;
  // Stage II advances the clock and the step counter together: boundary
  // conditions, forces and breaks of this pass belong to step n+1 at t + dt.
  Integrator& integ = *plugins_.integrator;
  const bool may_reject = integ.rejects_steps();
  if (may_reject) save_step_start();
  forces_.set_stepping(true);
  forces_.set_timed(timed);
  for (std::size_t s = 0; s < stages_.size(); ++s) {
    if (!stages_[s].run) continue;  // VI and VII: the drivers'
    if (irreversible_suspended_ && (s == history_ || s == fracture_)) continue;
    const auto ts = timed ? Clock::now() : Clock::time_point{};
    stages_[s].run();
    if (s == 0) advance_clock();
    if (timed) stages_[s].seconds += std::chrono::duration<double>(Clock::now() - ts).count();
    if (may_reject && s == corrector_ && !integ.accept(world_)) {
      restore_step_start();
      set_dt(integ.next_dt(world_));
      ++rejected_;
      s = static_cast<std::size_t>(-1);  // the whole step again, from the predictor
    }
  }
  forces_.set_stepping(false);
  forces_.set_timed(false);
  stamp_breaks();  // breaks of the bond history stage, too
  set_dt(integ.next_dt(world_));
}

// State at the start of a step, for an integrator that may reject it: what the
// predictor, the loadings and the force laws change (positions, velocities,
// rotations, the clock, contact pairs and their history). Reuses its buffers.
void Pipeline::save_step_start() {
  const auto& P = world_.particles;
  auto& S = start_;
  S.x = P.x, S.y = P.y, S.vx = P.vx, S.vy = P.vy;
  if (P.has_rotations) S.theta = P.theta, S.omega = P.omega;
  S.time = world_.time;
  S.step = world_.step;
  S.time_origin = world_.time_origin;
  S.step_origin = world_.step_origin;
  const auto& C = world_.contacts;
  if (broad_phase_) S.ci = C.i, S.cj = C.j, S.slip = C.slip;
}

void Pipeline::restore_step_start() {
  auto& P = world_.particles;
  const auto& S = start_;
  P.x = S.x, P.y = S.y, P.vx = S.vx, P.vy = S.vy;
  if (P.has_rotations) P.theta = S.theta, P.omega = S.omega;
  world_.time = S.time;
  world_.step = S.step;
  world_.time_origin = S.time_origin;
  world_.step_origin = S.step_origin;
  // world_.dt stays the rejected trial's: next_dt() shrinks from it, so every
  // retry is strictly shorter and the redo ends (at dt_min at the latest).
  if (broad_phase_) {
    // The pairs and their history as they were; the retry's neighbour stage
    // rebuilds the list from these positions (and carries the history over).
    auto& C = world_.contacts;
    C.i = S.ci, C.j = S.cj, C.slip = S.slip;
    force_neighbors_ = true;
  }
}

}  // namespace fracdem
