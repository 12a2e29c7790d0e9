#include "simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>

#include "fracdem/atomic_file.hpp"
#include "fracdem/gather.hpp"
#include "json.hpp"
#include "resources.hpp"
#include "run_report.hpp"

namespace fs = std::filesystem;

namespace fracdem {

namespace {

// A build error located at a scene block: "file:line:col: error: path: message".
[[noreturn]] void fail(const Block& b, const std::string& key, const std::string& msg) {
  throw BuildError(Diagnostic{b.where, b.path + key, msg}.format());
}

// Runs a plugin's set-up; its errors are reported at the block that configured it.
template <class F>
void located(const Block& b, F&& f) {
  try {
    f();
  } catch (const BuildError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    // Plugins name the key themselves ("loading[0].group: ..."); keep theirs.
    if (msg.rfind(b.path, 0) == 0) throw BuildError(Diagnostic{b.where, "", msg}.format());
    fail(b, "", msg);
  }
}

// Creates the plugin of a block and checks that it implements its family's base class.
std::unique_ptr<Plugin> create(const Block& b, const FamilyInfo& f) {
  Plugin* raw = nullptr;
  located(b, [&] { raw = b.plugin->descriptor->create(b.params); });
  if (!f.implements(raw)) {
    delete raw;
    fail(b, "", "plugin '" + b.type + "' from " + b.plugin->library + " does not implement the " + b.family +
                    " interface");
  }
  return std::unique_ptr<Plugin>(raw);
}

template <class T>
T* as(const std::unique_ptr<Plugin>& p) {
  return static_cast<T*>(p.get());  // create() checked the family's base class
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Path-halving union–find over a caller-owned parent array (no allocation per check).
std::uint32_t uf_find(std::vector<std::uint32_t>& parent, std::uint32_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

Simulation::Simulation(const Scene& scene, PluginCatalog& catalog) : scene_(scene), catalog_(catalog) {
  build_world();
  build_pipeline();
  reset_output_schedule();  // a session stepped by hand checkpoints the schedule too
}

Simulation::~Simulation() = default;

void Simulation::build_world() {
  world_.seed = scene_.seed;
  for (const FamilyInfo& f : families())
    for (const Block& b : scene_.of(f.id)) plugins_.push_back({&b, &f, create(b, f)});
  for (const auto& e : plugins_) {
    switch (e.family->id) {
      case FamilyId::generator: generator_ = as<Generator>(e.plugin); break;
      case FamilyId::bond:
        bond_laws_.push_back(as<BondLaw>(e.plugin));
        bond_names_.push_back(e.block->type);
        break;
      case FamilyId::fracture: fracture_.push_back(as<FractureLaw>(e.plugin)); break;
      case FamilyId::contact:
        if (contact_)
          fail(*e.block, "", "one contact law per scene for now; " + scene_.contacts()[0].path + " is already there");
        contact_ = as<ContactLaw>(e.plugin);
        break;
      case FamilyId::wall: walls_.push_back(as<Wall>(e.plugin)); break;
      case FamilyId::integrator: integrator_ = as<Integrator>(e.plugin); break;
      case FamilyId::loading: loadings_.push_back(as<Loading>(e.plugin)); break;
      case FamilyId::damping: damping_ = as<ForceField>(e.plugin); break;
      case FamilyId::output: outputs_.push_back(as<Output>(e.plugin)); break;
      case FamilyId::analysis: analyses_.push_back(as<Analysis>(e.plugin)); break;
    }
  }

  bool rotations = false;
  for (const auto& e : plugins_) rotations |= e.plugin->needs().rotations;
  if (rotations && !integrator_->integrates_rotations()) {
    std::string who;
    for (const auto& e : plugins_)
      if (e.plugin->needs().rotations)
        who += (who.empty() ? "" : ", ") + e.block->path + " (" + e.block->type + ")";
    fail(scene_.integrator(), ".type", "integrator '" + scene_.integrator().type +
                                           "' has no rotational degrees of freedom, but " + who + " needs them");
  }

  // Before generate() allocates anything: a scene too large for the machine
  // fails here, with the estimate, not with an out-of-memory kill later.
  if (const std::string too_large = check_model_size(generator_->estimate(), {rotations, contact_ != nullptr});
      !too_large.empty())
    fail(scene_.model(), "", too_large);
  GeneratedModel model;
  located(scene_.model(), [&] { generator_->generate(world_.seed, model); });
  world_.particles = std::move(model.particles);
  if (world_.particles.has_polygons && !walls_.empty() && !rotations) {
    // A wall pushes a polygon at the overlap centroid, off its centre: moments.
    if (!integrator_->integrates_rotations())
      fail(scene_.integrator(), ".type", "integrator '" + scene_.integrator().type +
                                           "' has no rotational degrees of freedom, but the walls of this scene "
                                           "push polygon particles off their centres");
    rotations = true;
  }
  if (rotations && !world_.particles.has_rotations)
    fail(scene_.model(), "", "a plugin of this scene needs rotational degrees of freedom, but generator '" +
                               scene_.model().type + "' gives its particles no moment of inertia");
  if (!rotations && world_.particles.has_rotations) {
    // Nobody needs rotations: drop the columns, so no stage touches them.
    auto& Q = world_.particles;
    Q.has_rotations = false;
    for (auto* c : {&Q.theta, &Q.theta0, &Q.omega, &Q.torque, &Q.inertia, &Q.inv_inertia}) std::vector<double>().swap(*c);
  }
  auto& P = world_.particles;
  if (P.has_polygons) {
    // Particles after the last polygon are disks: complete their offsets.
    if (P.vertex_offset.size() != P.n + 1)
      fail(scene_.model(), "", "generator '" + scene_.model().type + "' left the polygon offsets unsized");
    for (std::size_t q = 1; q <= P.n; ++q) P.vertex_offset[q] = std::max(P.vertex_offset[q], P.vertex_offset[q - 1]);
    if (P.vertex_offset[P.n] != P.vertex_x.size() || P.vertex_y.size() != P.vertex_x.size())
      fail(scene_.model(), "", "generator '" + scene_.model().type + "' stored inconsistent polygon vertices");
  }
  P.x0 = P.x;
  P.y0 = P.y;
  if (rotations) P.theta0 = P.theta;
  for (std::size_t p = 0; p < P.n; ++p) {
    if (!(P.mass[p] > 0))
      fail(scene_.model(), "", "particle " + std::to_string(p) + " has mass " + std::to_string(P.mass[p]) +
                                 "; every particle needs a positive mass");
    P.inv_mass_x[p] = P.inv_mass_y[p] = 1.0 / P.mass[p];
    if (rotations) P.inv_inertia[p] = P.inertia[p] > 0 ? 1.0 / P.inertia[p] : 0.0;
  }
  world_.section_x = model.section_x;
  world_.section_y = model.section_y;
  if (model.group_names.size() > 32)
    fail(scene_.model(), "", "generator '" + scene_.model().type + "' names " + std::to_string(model.group_names.size()) +
                               " particle groups; the group flags hold 32");
  world_.group_names = model.group_names;

  // Assign each generated bond family to exactly one bond law.
  std::vector<int> law_of_family(model.families.size(), -1);
  for (std::size_t l = 0; l < scene_.bonds().size(); ++l) {
    const auto& fam = scene_.bonds()[l].bond_family;
    if (fam.empty()) {
      if (scene_.bonds().size() > 1)
        fail(scene_.bonds()[l], "", "with several bond laws each needs 'family:' naming the bonds it takes; the model makes: " +
                                      join(model.families));
      std::fill(law_of_family.begin(), law_of_family.end(), static_cast<int>(l));
      continue;
    }
    auto it = std::find(model.families.begin(), model.families.end(), fam);
    if (it == model.families.end())
      fail(scene_.bonds()[l], ".family", "the model makes no bond family '" + fam + "'; it makes: " + join(model.families));
    const std::size_t f = it - model.families.begin();
    if (law_of_family[f] >= 0)
      fail(scene_.bonds()[l], ".family", "family '" + fam + "' already goes to " + scene_.bonds()[law_of_family[f]].path);
    law_of_family[f] = static_cast<int>(l);
  }
  world_.bonds.resize(bond_laws_.size());
  for (std::size_t l = 0; l < bond_laws_.size(); ++l) {
    world_.bonds[l].law = bond_names_[l];
    world_.bonds[l].family = scene_.bonds()[l].bond_family;
  }
  // A scene without bond laws takes none of the generated bonds (loose particles).
  if (bond_laws_.empty()) {
    dropped_bonds_ = model.bonds.size();
    model.bonds.clear();
  }
  for (std::size_t k = 0; k < model.bonds.size(); ++k) {
    const auto& gb = model.bonds[k];
    const int l = law_of_family[gb.family];
    if (l < 0)
      fail(scene_.model(), "", "the model makes bonds of family '" + model.families[gb.family] +
                                 "' but no bond law takes them: add a bond block with 'family: " +
                                 model.families[gb.family] + "'");
    const double dx = P.x[gb.j] - P.x[gb.i], dy = P.y[gb.j] - P.y[gb.i];
    auto& tab = world_.bonds[l];
    // Widths: all bonds of a table or none (the law then uses its own section).
    const bool first = tab.size() == 0;
    if (first && gb.width > 0) tab.width.reserve(model.bonds.size());
    if (!first && (gb.width > 0) != !tab.width.empty())
      fail(scene_.model(), "", "generator '" + scene_.model().type + "' gave a width to some bonds of family '" +
                                 model.families[gb.family] + "' but not to others (bond " + std::to_string(k) +
                                 "): every bond of a bond block needs one, or none");
    if (gb.width > 0) tab.width.push_back(gb.width);
    // Inclinations: a column from the first inclined bond on, zeros before it (the
    // first bond itself may be the inclined one: the column is then still empty).
    if (gb.inclination != 0 || !tab.inclination.empty()) {
      tab.inclination.resize(tab.size(), 0.0);
      tab.inclination.push_back(gb.inclination);
    }
    tab.add(gb.i, gb.j, k, std::sqrt(dx * dx + dy * dy));
  }
  std::size_t total = 0;
  for (std::size_t l = 0; l < bond_laws_.size(); ++l) {
    auto& inc = world_.bonds[l].inclination;
    if (!inc.empty()) inc.resize(world_.bonds[l].size(), 0.0);  // bonds after the last inclined one
    world_.bonds[l].finalize(P.n, rotations);
    located(scene_.bonds()[l], [&] { bond_laws_[l]->init(world_, world_.bonds[l]); });
    total += world_.bonds[l].size();
  }
  world_.breaks.reserve(total);
  for (std::size_t k = 0; k < fracture_.size(); ++k) located(scene_.fracture()[k], [&] { fracture_[k]->init(world_); });
  for (std::size_t k = 0; k < loadings_.size(); ++k) located(scene_.loading()[k], [&] { loadings_[k]->init(world_); });
  if (damping_) located(*scene_.damping(), [&] { damping_->init(world_); });
  if (contact_) {
    located(scene_.contacts()[0], [&] { contact_->init(world_); });
    double rmax = 0;
    for (double r : P.radius) rmax = std::max(rmax, r);
    const double skin = scene_.neighbors && scene_.neighbors->has("skin") ? scene_.neighbors->number("skin")
                                                                          : 0.2 * rmax;
    if (!(skin > 0)) fail(scene_.contacts()[0], "", "particles have no radius: the broad phase needs radii > 0");
    broad_phase_ = std::make_unique<BroadPhase>(skin);
  }
  if (scene_.gravity) gravity_ = true, g_ = scene_.gravity->vec2("g");
  for (std::size_t k = 0; k < walls_.size(); ++k) located(scene_.walls()[k], [&] { walls_[k]->init(world_); });
  world_.dt = integrator_->initial_dt();
  track_residual_ = scene_.stop.has("residual_force");
  for (std::size_t k = 0; k < analyses_.size(); ++k) {
    located(scene_.analyses()[k], [&] { analyses_[k]->init(world_); });
    analysis_columns_.push_back(analyses_[k]->columns());
  }
  for (std::size_t k = 0; k < loadings_.size(); ++k)
    if (loadings_[k]->imposes_strain()) {
      if (strain_loading_ >= 0)
        fail(scene_.loading()[k], "", "a second loading that imposes the strain; " + scene_.loading()[strain_loading_].path +
                                        " already does (the strain observable needs one)");
      strain_loading_ = static_cast<int>(k);
    }

  // Strain and stress come from the outermost loading groups along the axis.
  axis_ = scene_.measure.has("axis") && scene_.measure.string("axis") == "y" ? 1 : 0;
  double cmin = 1e300, cmax = -1e300;
  for (std::size_t k = 0; k < loadings_.size(); ++k) {
    const auto& m = loadings_[k]->members();
    if (m.empty()) continue;
    double c = 0;
    for (auto p : m) c += axis_ ? P.y0[p] : P.x0[p];
    c /= m.size();
    if (c < cmin) cmin = c, lo_load_ = static_cast<int>(k);
    if (c > cmax) cmax = c, hi_load_ = static_cast<int>(k);
  }
  if (lo_load_ == hi_load_) lo_load_ = hi_load_ = -1;
  gauge_length_ = lo_load_ >= 0 ? cmax - cmin : 0.0;
  if (scene_.quasi_static) setup_quasi_static();
}

void Simulation::build_pipeline() {
  // A built-in's library reads "(built-in)" already: no second pair of brackets.
  auto lib = [](const Block& b) {
    const std::string& l = b.plugin->library;
    return b.type + (l.rfind('(', 0) == 0 ? " " + l : " (" + l + ")");
  };
  stages_.push_back({"II predictor", lib(scene_.integrator()), [this] { integrator_->predict(world_); }});
  std::string moving;
  for (std::size_t k = 0; k < loadings_.size(); ++k)
    if (loadings_[k]->prescribes_motion()) moving += (moving.empty() ? "" : ", ") + scene_.loading()[k].type;
  if (!moving.empty())
    stages_.push_back({"II.4 boundary conditions", moving, [this] {
                         for (auto& l : loadings_)
                           if (l->prescribes_motion()) l->apply(world_, load_clock());
                         if (quasi_static_) hold_prescribed();
                       }});
  // Table 1's neighbour update (VI.2) runs here, on the positions the forces will
  // see: checked after the corrector, a pair could approach by 2|v|Δt unseen.
  if (contact_)
    stages_.push_back({"II.5 neighbors", "broad phase: cell grid, Verlet skin " + std::to_string(broad_phase_->skin()),
                       [this] {
                         update_neighbors(force_neighbors_);  // forced after a rejected step
                         force_neighbors_ = false;
                       }});
  std::string forces;
  for (auto& b : scene_.bonds()) forces += (forces.empty() ? "" : ", ") + lib(b);
  if (contact_) forces += (forces.empty() ? "" : ", ") + lib(scene_.contacts()[0]);
  for (auto& b : scene_.walls()) forces += (forces.empty() ? "" : ", ") + b.type + " wall (built-in)";
  if (gravity_) forces += (forces.empty() ? "" : ", ") + std::string("gravity (built-in)");
  for (std::size_t k = 0; k < loadings_.size(); ++k)
    if (loadings_[k]->adds_forces()) forces += (forces.empty() ? "" : ", ") + scene_.loading()[k].type + " (loading)";
  if (scene_.damping()) forces += (forces.empty() ? "" : ", ") + lib(*scene_.damping());
  stages_.push_back({"III forces", forces.empty() ? "none" : forces, [this] { compute_forces(); }});
  // --profile splits stage III by contributor: which law dominates a scene.
  force_parts_.clear();
  for (std::size_t l = 0; l < scene_.bonds().size(); ++l)
    force_parts_.push_back({"bonds " + bond_names_[l], "family " + world_.bonds[l].family + ", with its gather", {}});
  if (contact_) force_parts_.push_back({"contacts " + scene_.contacts()[0].type, "with its gather", {}});
  force_parts_.push_back({"walls, gravity, loadings, damping", "", {}});
  corrector_stage_ = stages_.size();
  stages_.push_back({"IV corrector", lib(scene_.integrator()), [this] { integrator_->correct(world_); }});
  std::string history;
  for (std::size_t l = 0; l < bond_laws_.size(); ++l)
    if (bond_laws_[l]->has_history()) history += (history.empty() ? "" : ", ") + lib(scene_.bonds()[l]);
  if (!history.empty()) stages_.push_back({"V bond history", history, [this] { commit_bond_history(); }});
  if (!fracture_.empty()) {
    std::string d;
    for (auto& b : scene_.fracture()) d += (d.empty() ? "" : ", ") + lib(b);
    stages_.push_back({"V fracture criterion", d, [this] { check_fracture(); }});
  }

}

void Simulation::compute_forces() {
  // Per-contributor timing, only while --profile times a step (two clock reads per law).
  const bool timed = time_force_parts_ && force_parts_.size() == bond_laws_.size() + (contact_ ? 2 : 1);
  auto tick = timed ? Clock::now() : Clock::time_point{};
  auto lap = [&](std::size_t part) {
    if (!timed) return;
    const auto now = Clock::now();
    force_parts_[part].seconds += std::chrono::duration<double>(now - tick).count();
    tick = now;
  };
  auto& P = world_.particles;
  {
    // On the team like every other per-particle pass of the step: left serial,
    // three passes over the particles (fx, fy, torque) wait for one thread.
    double *fx = P.fx.data(), *fy = P.fy.data(), *tq = P.has_rotations ? P.torque.data() : nullptr;
    parallel_for(static_cast<long>(P.n), [=](long p) {
      fx[p] = 0.0;
      fy[p] = 0.0;
      if (tq) tq[p] = 0.0;
    });
  }
  for (std::size_t l = 0; l < bond_laws_.size(); ++l) {
    bond_laws_[l]->compute(P, world_.bonds[l]);
    gather_bond_forces(world_.bonds[l], P);
    lap(l);
  }
  world_.contacts.dt = stepping_ ? world_.dt : 0.0;  // history grows with simulated time only (walls too)
  if (contact_) {
    contact_->compute(P, world_.contacts);
    gather_slot_forces(world_.contacts, P);
    lap(bond_laws_.size());
  }
  for (auto& wl : walls_) wl->add_forces(world_, load_clock());
  if (gravity_) {
    double *fx = P.fx.data(), *fy = P.fy.data();
    const double *m = P.mass.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
    const double gx = g_.x, gy = g_.y;
    parallel_for(static_cast<long>(P.n), [=](long p) {
      if (imx[p] != 0.0) fx[p] += m[p] * gx;  // prescribed components carry no body force
      if (imy[p] != 0.0) fy[p] += m[p] * gy;
    });
  }
  for (auto& l : loadings_)
    if (l->adds_forces()) l->add_forces(world_, load_clock());
  // The out-of-balance load of the free components, before damping adds its share.
  if (track_residual_) residual_ = free_force_max();
  if (damping_) damping_->add_forces(world_);
  lap(force_parts_.size() - 1);
}

std::size_t Simulation::commit_bond_history() {
  std::size_t n = 0;
  for (std::size_t l = 0; l < bond_laws_.size(); ++l)
    if (bond_laws_[l]->has_history()) n += bond_laws_[l]->commit(world_, static_cast<std::uint32_t>(l));
  return n;
}

std::size_t Simulation::check_fracture() {
  std::size_t n = 0;
  for (auto& f : fracture_) n += f->check(world_);
  return n;
}

void Simulation::update_neighbors(bool force) {
  if (broad_phase_) broad_phase_->update(world_, world_.contacts, world_.particles.has_rotations, force);
}

void Simulation::prepare() {
  if (prepared_) return;
  for (auto& l : loadings_) l->apply(world_, load_clock());
  if (quasi_static_) hold_prescribed();
  update_neighbors(true);
  check_time_step();
  compute_forces();
  integrator_->init(world_);
  prepared_ = true;
}

// State at the start of a step, for an integrator that may reject it: what the
// predictor, the loadings and the force laws change (positions, velocities,
// rotations, the clock, contact pairs and their history). Reuses its buffers.
void Simulation::save_step_start() {
  const auto& P = world_.particles;
  auto& S = step_start_;
  S.x = P.x, S.y = P.y, S.vx = P.vx, S.vy = P.vy;
  if (P.has_rotations) S.theta = P.theta, S.omega = P.omega;
  S.time = world_.time;
  S.step = world_.step;
  const auto& C = world_.contacts;
  if (broad_phase_) S.ci = C.i, S.cj = C.j, S.slip = C.slip;
}

void Simulation::restore_step_start() {
  auto& P = world_.particles;
  const auto& S = step_start_;
  P.x = S.x, P.y = S.y, P.vx = S.vx, P.vy = S.vy;
  if (P.has_rotations) P.theta = S.theta, P.omega = S.omega;
  world_.time = S.time;
  world_.step = S.step;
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

double Simulation::critical_dt() const {
  return mode_.omega_max > 0 ? integrator_->stability_limit() / mode_.omega_max : HUGE_VAL;
}

std::string Simulation::describe_mode(const char* what) const {
  const std::size_t p = mode_.particle;
  std::ostringstream os;
  os << what << " " << critical_dt() << " = " << integrator_->stability_limit() << " / omega_max ("
     << scene_.integrator().type << "), omega_max = " << mode_.omega_max << " rad/s, a mode largest at particle " << p
     << (mode_.rotation ? " (rotation)" : "") << " at (" << mode_.x << ", " << mode_.y << ")";
  return os.str();
}

// The scene's highest frequency against the integrator's stability limit L
// (docs/physics.md "Critical time step"): a warning when ω_max Δt > 1, where the
// fastest mode gets fewer than 2π ≈ 6 steps per period and is badly resolved
// by any scheme; a stronger one within 10 % of L; the strongest past L, where
// the run cannot stay stable.
void Simulation::check_time_step() {
  mode_ = estimate_highest_frequency(world_, [this] { compute_forces(); }, 40, world_.seed);
  warnings_.clear();
  if (!(mode_.omega_max > 0)) return;
  const double wdt = mode_.omega_max * world_.dt, limit = integrator_->stability_limit();
  const double wmax = mode_.omega_max * integrator_->max_dt();
  if (integrator_->max_dt() > world_.dt && wmax > limit) {
    // An error estimate is small near equilibrium (a relaxing load step, a
    // settled pile): the step grows to dt_max there and the run oscillates at
    // the stability limit instead of coming to rest.
    std::ostringstream os;
    const Location& at = scene_.integrator().where;
    os << at.file << ":" << at.line << ":" << at.column << ": warning: the largest step " << integrator_->max_dt()
       << " of " << scene_.integrator().type << " gives omega_max dt = " << wmax << ", beyond its stability limit "
       << limit << ": near equilibrium, where the error estimate is small, the step grows past it and the motion "
       << "never comes to rest. " << describe_mode("Critical time step")
       << ". Set integrator.dt_max below the critical step.";
    warnings_.push_back(os.str());
  }
  if (wdt <= std::min(1.0, 0.9 * limit)) return;
  std::ostringstream os;
  const Location& at = scene_.integrator().where;
  os << at.file << ":" << at.line << ":" << at.column << ": warning: integrator.dt = " << world_.dt
     << " gives omega_max dt = " << wdt;
  if (wdt > limit)
    os << ", beyond the stability limit " << limit << " of " << scene_.integrator().type << ": the run will blow up. ";
  else if (wdt > 0.9 * limit)
    os << ", within 10 % of the stability limit " << limit << " of " << scene_.integrator().type
       << ": the run may blow up as contacts stiffen. ";
  else
    os << " > 1: the fastest mode is resolved by fewer than 6 steps per period. ";
  os << describe_mode("Critical time step") << ". Reduce integrator.dt (to 0.2 of the critical step for accuracy).";
  warnings_.push_back(os.str());
}

void Simulation::step() { step(false); }

void Simulation::step(bool timed) {
  prepare();
  // Stage II advances the clock and the step counter together: boundary
  // conditions, forces and breaks of this pass belong to step n+1 at t + dt.
  const bool may_reject = integrator_->rejects_steps();
  if (may_reject) save_step_start();
  stepping_ = true;
  time_force_parts_ = timed;
  for (std::size_t s = 0; s < stages_.size(); ++s) {
    const auto ts = timed ? Clock::now() : Clock::time_point{};
    stages_[s].run();
    if (s == 0) {
      world_.time += world_.dt;
      ++world_.step;
    }
    if (timed) stages_[s].seconds += seconds_since(ts);
    if (may_reject && s == corrector_stage_ && !integrator_->accept(world_)) {
      restore_step_start();
      world_.dt = integrator_->next_dt(world_);
      ++rejected_steps_;
      s = static_cast<std::size_t>(-1);  // the whole step again, from the predictor
    }
  }
  stepping_ = false;
  time_force_parts_ = false;
  world_.dt = integrator_->next_dt(world_);
}

double Simulation::free_force_max() const {
  const auto& P = world_.particles;
  const double *fx = P.fx.data(), *fy = P.fy.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
  const double *tq = P.has_rotations ? P.torque.data() : nullptr, *ii = P.has_rotations ? P.inv_inertia.data() : nullptr;
  // Every step of a run with stop.residual_force: a maximum, the same for any split.
  return parallel_max(static_cast<long>(P.n), 0.0, [=](long p) {
    double r = 0;
    if (imx[p] != 0.0) r = std::max(r, std::fabs(fx[p]));
    if (imy[p] != 0.0) r = std::max(r, std::fabs(fy[p]));
    if (tq && ii[p] != 0.0) r = std::max(r, std::fabs(tq[p]));
    return r;
  });
}

double Simulation::kinetic_energy() const {
  const auto& P = world_.particles;
  const double *m = P.mass.data(), *vx = P.vx.data(), *vy = P.vy.data();
  const double *I = P.has_rotations ? P.inertia.data() : nullptr, *om = P.has_rotations ? P.omega.data() : nullptr;
  // Every observed row and every relaxation check of the quasi-static driver;
  // parallel_sum's fixed blocks keep the bits independent of the thread count.
  return parallel_add(static_cast<long>(P.n), [=](long p, double& e) {
    e += 0.5 * m[p] * (vx[p] * vx[p] + vy[p] * vy[p]);
    if (I) e += 0.5 * I[p] * om[p] * om[p];
  });
}

double Simulation::potential_energy() const {
  double e = 0;
  for (std::size_t l = 0; l < bond_laws_.size(); ++l) e += bond_laws_[l]->energy(world_.particles, world_.bonds[l]);
  if (contact_) e += contact_->energy(world_.particles, world_.contacts);
  for (auto& wl : walls_) e += wl->energy(world_, world_.time);
  return e;
}

double Simulation::current_strain() const {
  const auto& P = world_.particles;
  if (strain_loading_ >= 0) return loadings_[strain_loading_]->imposed_strain(load_clock());
  if (lo_load_ < 0) return 0.0;
  auto mean_u = [&](const Loading& l) {
    double u = 0;
    for (auto p : l.members()) u += axis_ ? P.y[p] - P.y0[p] : P.x[p] - P.x0[p];
    return u / l.members().size();
  };
  return (mean_u(*loadings_[hi_load_]) - mean_u(*loadings_[lo_load_])) / gauge_length_;
}

Observables Simulation::observe() const {
  Observables o;
  const auto& P = world_.particles;
  const double strain = current_strain();
  double stress = 0, load = 0;
  if (strain_loading_ >= 0) {
    const Loading& l = *loadings_[strain_loading_];
    stress = l.imposed_stress(world_);
    load = stress * (l.strain_axis() ? world_.section_y : world_.section_x);
  } else if (lo_load_ >= 0) {
    // The material pulls the upper group back: its reaction is minus the force on it.
    for (auto p : loadings_[hi_load_]->members()) load -= axis_ ? P.fy[p] : P.fx[p];
    stress = load / (axis_ ? world_.section_y : world_.section_x);
  }
  std::size_t bonds = 0;
  for (auto& t : world_.bonds) bonds += t.size();
  o.names = {"time", "step", "dt", "strain", "stress", "load", "broken_bonds", "intact_bonds", "kinetic_energy",
             "potential_energy"};
  if (quasi_static_) o.names.insert(o.names.end(), {"load_step", "relax_steps", "relaxed"});
  if (track_residual_) o.names.push_back("residual_force");
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    o.names.push_back("wall" + std::to_string(k) + "_fx");
    o.names.push_back("wall" + std::to_string(k) + "_fy");
    o.names.push_back("wall" + std::to_string(k) + "_ux");
    o.names.push_back("wall" + std::to_string(k) + "_uy");
  }
  std::vector<double> common = {world_.time,
              static_cast<double>(world_.step),
              world_.dt,
              strain,
              stress,
              load,
              static_cast<double>(world_.broken_count()),
              static_cast<double>(bonds - world_.broken_count()),
              kinetic_energy(),
              potential_energy()};
  if (quasi_static_)
    common.insert(common.end(), {static_cast<double>(load_step_), static_cast<double>(relax_steps_), relaxed_ ? 1.0 : 0.0});
  if (track_residual_) common.push_back(residual_);
  for (auto& wl : walls_) {
    common.push_back(wl->force().x);
    common.push_back(wl->force().y);
    const Vec2 u = wl->displacement(load_clock());
    common.push_back(u.x);
    common.push_back(u.y);
  }
  o.values = std::move(common);
  // Analyses see the kernel's columns and append their own.
  for (std::size_t k = 0; k < analyses_.size(); ++k) {
    const auto& cols = analysis_columns_[k];
    analysis_values_.assign(cols.size(), 0.0);
    analyses_[k]->evaluate(world_, o, analysis_values_.data());
    o.names.insert(o.names.end(), cols.begin(), cols.end());
    o.values.insert(o.values.end(), analysis_values_.begin(), analysis_values_.end());
  }
  return o;
}

bool Simulation::broken_in_two() const {
  if (lo_load_ < 0) return false;
  auto& parent = uf_parent_;
  auto& lo_root = uf_mark_;
  parent.resize(world_.particles.n);  // allocates on the first call only
  lo_root.assign(world_.particles.n, 0);
  std::iota(parent.begin(), parent.end(), 0u);
  for (auto& t : world_.bonds)
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) parent[uf_find(parent, t.i[b])] = uf_find(parent, t.j[b]);
  for (auto p : loadings_[lo_load_]->members()) lo_root[uf_find(parent, p)] = 1;
  for (auto p : loadings_[hi_load_]->members())
    if (lo_root[uf_find(parent, p)]) return false;
  return true;
}

void Simulation::check_finite() const {
  const auto& P = world_.particles;
  const long n = static_cast<long>(P.n);
  // Each check is first a count on the team (order-free); only when it finds
  // something does the serial loop below look for the first particle to name.
  const double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data(), *fx = P.fx.data(),
               *fy = P.fy.data();
  const double *th = P.has_rotations ? P.theta.data() : nullptr, *om = P.has_rotations ? P.omega.data() : nullptr,
               *tq = P.has_rotations ? P.torque.data() : nullptr;
  const long non_finite = parallel_count(n, [=](long p) -> long {
    bool ok = std::isfinite(x[p]) & std::isfinite(y[p]) & std::isfinite(vx[p]) & std::isfinite(vy[p]) &
              std::isfinite(fx[p]) & std::isfinite(fy[p]);
    if (th) ok &= std::isfinite(th[p]) & std::isfinite(om[p]) & std::isfinite(tq[p]);
    return !ok;
  });
  for (std::size_t p = 0; non_finite > 0 && p < P.n; ++p) {
    const bool rot_bad = P.has_rotations && (!std::isfinite(P.theta[p]) || !std::isfinite(P.omega[p]) ||
                                             !std::isfinite(P.torque[p]));
    if (!std::isfinite(P.x[p]) || !std::isfinite(P.y[p]) || !std::isfinite(P.vx[p]) || !std::isfinite(P.vy[p]) ||
        !std::isfinite(P.fx[p]) || !std::isfinite(P.fy[p]) || rot_bad) {
      std::ostringstream os;
      os << "the state became non-finite at step " << world_.step << " (t = " << world_.time << "): particle " << p
         << " has position (" << P.x[p] << ", " << P.y[p] << "), velocity (" << P.vx[p] << ", " << P.vy[p]
         << "), force (" << P.fx[p] << ", " << P.fy[p] << ")";
      if (P.has_rotations)
        os << ", rotation " << P.theta[p] << ", angular velocity " << P.omega[p] << ", moment " << P.torque[p];
      os << ". Likely cause: the time step " << world_.dt << " is too large; "
         << describe_mode("critical time step at the start") << " (reduce integrator.dt)";
      throw InstabilityError(os.str());
    }
  }
  // Energy blow-up beyond the scene's threshold (stop.max_kinetic_energy).
  if (scene_.stop.has("max_kinetic_energy")) {
    const double limit = scene_.stop.number("max_kinetic_energy");
    const double* m = P.mass.data();
    const double* I = P.has_rotations ? P.inertia.data() : nullptr;
    auto energy_of = [=](long p) {
      double ep = 0.5 * m[p] * (vx[p] * vx[p] + vy[p] * vy[p]);
      if (I) ep += 0.5 * I[p] * om[p] * om[p];
      return ep;
    };
    const double e = parallel_sum(n, energy_of);
    if (e > limit) {
      double top = -1;
      std::size_t who = 0;
      for (long p = 0; p < n; ++p)
        if (const double ep = energy_of(p); ep > top) top = ep, who = static_cast<std::size_t>(p);
      std::ostringstream os;
      os << "the kinetic energy " << e << " passed stop.max_kinetic_energy = " << limit << " at step " << world_.step
         << " (t = " << world_.time << "); the most energetic particle is " << who << " at (" << P.x[who] << ", "
         << P.y[who] << ") with " << top << ". Likely cause: an instability; "
         << describe_mode("critical time step at the start") << " (reduce integrator.dt), or loads doing more work "
         << "than the threshold allows";
      throw InstabilityError(os.str());
    }
  }
  // Runaway: a free particle moving more than half its radius in one step has
  // left any stable, resolved motion (a contact would jump from apart to deep
  // overlap); stop before the numbers turn into NaN.
  const double dt = world_.dt;
  const double *r = P.radius.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
  const long running = parallel_count(n, [=](long p) -> long {
    if (!(r[p] > 0)) return 0;
    const double sx = imx[p] != 0 ? vx[p] : 0.0, sy = imy[p] != 0 ? vy[p] : 0.0;
    return std::sqrt(sx * sx + sy * sy) * dt > 0.5 * r[p];
  });
  for (std::size_t p = 0; running > 0 && p < P.n; ++p) {
    if (!(P.radius[p] > 0)) continue;
    const double sx = P.inv_mass_x[p] != 0 ? P.vx[p] : 0.0, sy = P.inv_mass_y[p] != 0 ? P.vy[p] : 0.0;
    const double per_step = std::sqrt(sx * sx + sy * sy) * dt;
    if (per_step > 0.5 * P.radius[p]) {
      std::ostringstream os;
      os << "the motion ran away at step " << world_.step << " (t = " << world_.time << "): particle " << p
         << " at (" << P.x[p] << ", " << P.y[p] << ") moves " << per_step / P.radius[p]
         << " of its radius per step (speed " << std::sqrt(sx * sx + sy * sy) << ", dt " << dt
         << "). Likely cause: an instability; " << describe_mode("critical time step at the start")
         << " (reduce integrator.dt), or a loading or initial velocity far faster than intended";
      throw InstabilityError(os.str());
    }
  }
}

std::string Simulation::describe_pipeline() const {
  std::ostringstream os;
  const auto& P = world_.particles;
  std::size_t bonds = 0;
  for (auto& t : world_.bonds) bonds += t.size();
  os << "scene: " << scene_.file << "\n";
  os << "model: " << scene_.model().type << " (" << scene_.model().plugin->library << "): " << P.n << " particles, "
     << bonds << " bonds\n";
  for (std::size_t l = 0; l < world_.bonds.size(); ++l)
    os << "  bond table " << l << ": " << bond_names_[l] << ", " << world_.bonds[l].size() << " bonds"
       << (world_.bonds[l].family.empty() ? "" : " (family " + world_.bonds[l].family + ")") << "\n";
  if (dropped_bonds_ > 0)
    os << "  " << dropped_bonds_ << " generated bonds not used: the scene has no bond law (loose particles)\n";
  // Every family of the table, with the scene's blocks of it.
  os << "plugins by family:\n";
  for (const FamilyInfo& f : families()) {
    std::string names;
    for (const auto& e : plugins_)
      if (e.family == &f) names += (names.empty() ? "" : ", ") + e.block->path + " " + e.block->type;
    os << "  " << f.name << " (" << f.scene_key << "): " << (names.empty() ? "none" : names) << "\n";
  }
  if (contact_)
    os << "  contacts: " << scene_.contacts()[0].type << ", " << world_.contacts.size()
       << " candidate pairs at the first build\n";
  os << "pipeline (seed Table 1), one call per plugin per step:\n";
  for (auto& s : stages_) os << "  " << s.name << ": " << s.detail << "\n";
  os << "  VI updates: stop conditions";
  if (scene_.stop.boolean("broken_in_two")) os << ", connectivity (broken_in_two)";
  if (track_residual_) os << ", static equilibrium (residual_force " << scene_.stop.number("residual_force") << ")";
  os << "\n";
  if (quasi_static_) {
    const Params& q = *scene_.quasi_static;
    os << "  quasi-static driver: strain steps of " << q.number("strain_step") << " to " << q.number("max_strain")
       << " (load time " << load_time_per_step_ << " per step), relaxed when E_kin <= "
       << q.number("kinetic_energy_ratio") << " E_pot after " << q.integer("quiet_steps") << " steps without a break"
       << (q.boolean("affine") ? ", affine increments" : "") << "\n";
  }
  for (std::size_t k = 0; k < analyses_.size(); ++k)
    os << "  analysis: " << scene_.analyses()[k].type << " (" << scene_.analyses()[k].plugin->library << "): "
       << join(analysis_columns_[k]) << "\n";
  if (!outputs_.empty()) {
    os << "  VII observe:";
    for (std::size_t k = 0; k < outputs_.size(); ++k)
      os << (k ? "," : "") << " " << scene_.output()[k].type << " every " << outputs_[k]->every()
         << (quasi_static_ ? " load steps" : "");
    os << "\n";
  } else {
    os << "  (no output stage: the scene asks for none)\n";
  }
  os << "not in the pipeline:";
  if (scene_.contacts().empty()) os << " contact detection (no contact law);";
  if (!gravity_) os << " gravity;";
  if (fracture_.empty()) os << " fracture criterion (no fracture law);";
  if (loadings_.empty()) os << " boundary conditions (no loading);";
  os << "\n";
  os << "state columns: x y x0 y0 vx vy fx fy mass inv_mass_x inv_mass_y radius group";
  if (P.has_rotations) os << " theta theta0 omega torque inertia inv_inertia";
  os << "\n";
  os << "rotational degrees of freedom: "
     << (P.has_rotations ? "integrated (a plugin needs them)" : "not integrated (no plugin needs them)") << "\n";
  os << "bond columns: i j id rest_length broken strain axial_force fxi fyi"
     << (P.has_rotations ? " phi_i phi_j ti tj shear_force" : "") << "\n";
  os << "time step: " << world_.dt << " (" << scene_.integrator().type << ")";
  if (prepared_ && mode_.omega_max > 0)
    os << "; omega_max dt = " << mode_.omega_max * world_.dt << "; " << describe_mode("critical time step");
  else if (prepared_)
    os << "; no stiff element at the initial state (no critical time step)";
  os << "\n";
  if (P.has_polygons) os << "polygon columns: vertex_offset vertex_x vertex_y (" << P.vertex_x.size() << " vertices)\n";
  if (strain_loading_ >= 0)
    os << "strain: imposed by " << scene_.loading()[strain_loading_].path << " (" << scene_.loading()[strain_loading_].type
       << "); stress: its work-conjugate reaction over the volume " << world_.section_x * world_.section_y << "\n";
  else if (lo_load_ >= 0)
    os << "strain: loading groups " << scene_.loading()[lo_load_].path << " and " << scene_.loading()[hi_load_].path
       << " along " << (axis_ ? "y" : "x") << ", gauge length " << gauge_length_ << "\n";
  else
    os << "strain and stress: not measured (needs two loading groups)\n";
  return os.str();
}

std::string Simulation::run_json(const RunResult* r, double wall, const std::string& status) const {
  std::ostringstream os;
  os << "{\n  \"fracdem_version\": " << json_string(kVersion) << ",\n  \"abi_version\": " << kAbiVersion
     << ",\n  \"status\": " << json_string(status);
  if (r) os << ",\n  \"stop_reason\": " << json_string(r->stop_reason);
  os << ",\n  \"scene_file\": " << json_string(scene_.file) << ",\n  \"seed\": " << world_.seed
     << ",\n  \"threads\": " << omp_get_max_threads() << ",\n  \"particles\": " << world_.particles.n
     << ",\n  \"steps\": " << world_.step << ",\n  \"time\": " << json_number(world_.time)
     << ",\n  \"wall_seconds\": " << json_number(wall)
     << ",\n  \"steps_per_second\": " << json_number(wall > 0 ? world_.step / wall : 0.0)
     << ",\n  \"broken_bonds\": " << world_.broken_count();
  if (track_residual_) os << ",\n  \"residual_force\": " << json_number(residual_);
  if (restarted_)
    os << ",\n  \"restarted_from\": " << json_string(restart_file_) << ",\n  \"restart_step\": " << restart_step_;
  if (last_checkpoint_ >= 0) os << ",\n  \"last_checkpoint_step\": " << last_checkpoint_;
  os << ",\n  \"plugins\": [";
  bool first = true;
  for (const auto& e : plugins_) {
    if (!e.family->in_run_json) continue;
    const Block* b = e.block;
    os << (first ? "\n" : ",\n") << "    {\"family\": " << json_string(b->family) << ", \"name\": " << json_string(b->type)
       << ", \"version\": " << json_string(b->plugin->descriptor->version)
       << ", \"library\": " << json_string(b->plugin->library) << "}";
    first = false;
  }
  os << "\n  ],\n  \"scene\": " << yaml_to_json(scene_.resolved, 2) << "\n}\n";
  return os.str();
}

RunResult Simulation::run(const RunOptions& opts) {
  omp_set_num_threads(std::max(1, opts.threads));
  RunResult result;
  const auto t0 = Clock::now();
  const bool write = !opts.out_dir.empty();
  if (write) open_folder(opts.out_dir);
  if (!restarted_) reset_output_schedule();
  // Quasi-static: every load step is observed (its stop conditions need the
  // analyses); the outputs that are due write it.
  auto record_load_step = [&](bool force) -> const Observables& { return record(force, true); };
  auto write_outputs = [&](bool force) { record(force, false); };

  const std::int64_t max_steps = scene_.stop.has("max_steps") ? scene_.stop.integer("max_steps") : -1;
  const double max_time = scene_.stop.has("max_time") ? scene_.stop.number("max_time") : -1;
  const bool stop_in_two = scene_.stop.boolean("broken_in_two");
  const double residual_tol = track_residual_ ? scene_.stop.number("residual_force") : 0.0;
  double steady_from = 0;
  for (auto& l : loadings_) steady_from = std::max(steady_from, l->steady_from());
  const std::int64_t check_every = scene_.stop.integer("check_every");
  ProgressLine progress(opts.quiet, max_steps, max_time);
  if (quasi_static_) progress.set_quasi_static(scene_.quasi_static->number("max_strain"), &load_step_);
  const std::int64_t finite_every = 16;
  observe_stage_ = Stage{"VII observe", "", {}};
  updates_stage_ = Stage{"VI updates", "", {}};

  try {
    if (write) open_outputs();
    prepare();
    check_finite();
    // The first state is recorded once: a restarted run has it already.
    if (quasi_static_) {
      if (!restarted_) record_load_step(true);
      run_quasi_static(opts, result, progress, record_load_step);
    }
    if (!quasi_static_ && !restarted_) write_outputs(true);
    for (; !quasi_static_;) {
      if (max_steps >= 0 && world_.step >= max_steps) { result.stop_reason = "max_steps reached"; break; }
      // Half a step of slack: the clock is a sum of steps and carries their rounding.
      if (max_time > 0 && world_.time >= max_time - 0.5 * world_.dt) { result.stop_reason = "max_time reached"; break; }
      if (opts.interrupt && opts.interrupt->load()) {
        // Between two steps, the outputs of the last one written: a checkpoint
        // here restarts exactly; the final outputs below come after it.
        write_checkpoint();
        result.status = RunStatus::Interrupted;
        result.stop_reason = "interrupted by a signal";
        break;
      }
      step(opts.profile);
      auto tu = Clock::now();
      if (world_.step % finite_every == 0) check_finite();
      bool split = false;
      if (stop_in_two && world_.broken_count() != breaks_seen_ && world_.step >= next_check_) {
        breaks_seen_ = world_.broken_count();
        next_check_ = world_.step + check_every;
        split = broken_in_two();
      }
      updates_stage_.seconds += seconds_since(tu);
      auto to = Clock::now();
      write_outputs(false);
      observe_stage_.seconds += seconds_since(to);
      if (checkpoint_every_ > 0 && world_.step % checkpoint_every_ == 0) write_checkpoint();
      if (split) { result.stop_reason = "broken in two"; break; }
      if (track_residual_ && residual_ <= residual_tol && world_.time >= steady_from) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "static equilibrium (residual force %.3g <= %.3g)", residual_, residual_tol);
        result.stop_reason = buf;
        break;
      }

      progress.update(world_, [this] { return current_strain(); });
    }
    // The guards once more on the final state: a run that ends between two
    // checks must not report success with a blown-up state.
    if (world_.step % finite_every != 0) check_finite();
    if (quasi_static_) record_load_step(true);
    else write_outputs(true);
    close_outputs();
  } catch (const std::exception& e) {
    result.status = RunStatus::Failed;
    result.stop_reason = e.what();
    // Keep what was written readable: write the state that failed, close every output.
    try {
      if (quasi_static_) record_load_step(true);
      else write_outputs(true);
    } catch (...) {
    }
    close_outputs();
  }
  result.steps = world_.step;
  result.wall_seconds = seconds_since(t0);
  progress.finish();
  if (write) finish_folder(result);
  if (opts.profile) print_profile(stages_, force_parts_, {&updates_stage_, &observe_stage_}, world_.step, result.wall_seconds);
  return result;
}

}  // namespace fracdem
