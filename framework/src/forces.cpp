#include "forces.hpp"

#include <chrono>
#include <cmath>

#include "fire.hpp"
#include "fracdem/gather.hpp"
#include "fracdem/parallel.hpp"

namespace fracdem {

std::string plugin_label(const Block& b) {
  // A built-in's library reads "(built-in)" already: no second pair of brackets.
  const std::string& l = b.plugin->library;
  return b.type + (l.rfind('(', 0) == 0 ? " " + l : " (" + l + ")");
}

ForceEvaluator::ForceEvaluator(const Scene& scene, World& world, PluginSet& plugins, const LoadClock& clock)
    : scene_(scene), world_(world), plugins_(plugins), clock_(clock) {
  if (scene_.gravity) gravity_ = true, g_ = scene_.gravity->vec2("g");
  // FIRE relaxation judges a load step by the out-of-balance force (quasi_static.cpp).
  // FIRE's velocity mixing is its damping: the scene's damping would only slow it down.
  const bool fire = scene_.quasi_static && relaxes_by_fire(*scene_.quasi_static);
  track_residual_ = scene_.stop.has("residual_force") || fire;
  damped_ = plugins_.damping != nullptr && !fire;
  // --profile splits stage III by contributor: which law dominates a scene.
  for (std::size_t l = 0; l < plugins_.bond_laws.size(); ++l)
    parts_.push_back({"bonds " + plugins_.bond_names[l],
                      (world_.bonds[l].family.empty() ? std::string("every bond")
                                                      : "family " + world_.bonds[l].family) + ", with its gather",
                      {}});
  if (plugins_.contact) parts_.push_back({"contacts " + scene_.contacts()[0].type, "with its gather", {}});
  parts_.push_back({"walls, gravity, loadings, damping", "", {}});
}

std::string ForceEvaluator::describe() const {
  std::string forces;
  auto add = [&](const std::string& s) { forces += (forces.empty() ? "" : ", ") + s; };
  for (auto& b : scene_.bonds()) add(plugin_label(b));
  if (plugins_.contact) add(plugin_label(scene_.contacts()[0]));
  for (auto& b : scene_.walls()) add(b.type + " wall (built-in)");
  if (gravity_) add("gravity (built-in)");
  for (std::size_t k = 0; k < plugins_.loadings.size(); ++k)
    if (plugins_.loadings[k]->adds_forces()) add(scene_.loading()[k].type + " (loading)");
  if (scene_.damping()) add(plugin_label(*scene_.damping()));
  return forces.empty() ? "none" : forces;
}

void ForceEvaluator::compute() {
  using Clock = std::chrono::steady_clock;
  // Per-contributor timing, only while --profile times a step (two clock reads per law).
  auto tick = timed_ ? Clock::now() : Clock::time_point{};
  auto lap = [&](std::size_t part) {
    if (!timed_) return;
    const auto now = Clock::now();
    parts_[part].seconds += std::chrono::duration<double>(now - tick).count();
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
  const auto& laws = plugins_.bond_laws;
  for (std::size_t l = 0; l < laws.size(); ++l) {
    laws[l]->compute(P, world_.bonds[l]);
    gather_bond_forces(world_.bonds[l], P);
    lap(l);
  }
  world_.contacts.dt = stepping_ ? world_.dt : 0.0;  // history grows with simulated time only (walls too)
  if (plugins_.contact) {
    plugins_.contact->compute(P, world_.contacts);
    gather_slot_forces(world_.contacts, P);
    lap(laws.size());
  }
  const double t = clock_.now();
  for (auto* wl : plugins_.walls) wl->add_forces(world_, t);
  if (gravity_) {
    double *fx = P.fx.data(), *fy = P.fy.data();
    const double *m = P.mass.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
    const double gx = g_.x, gy = g_.y;
    parallel_for(static_cast<long>(P.n), [=](long p) {
      if (imx[p] != 0.0) fx[p] += m[p] * gx;  // prescribed components carry no body force
      if (imy[p] != 0.0) fy[p] += m[p] * gy;
    });
  }
  for (auto* l : plugins_.loadings)
    if (l->adds_forces()) l->add_forces(world_, t);
  // The out-of-balance load of the free components, before damping adds its share.
  if (track_residual_) residual_ = free_force_max();
  if (damped_) plugins_.damping->add_forces(world_);
  lap(parts_.size() - 1);
}

double ForceEvaluator::free_force_max() const {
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

double ForceEvaluator::potential_energy() const {
  double e = 0;
  const auto& laws = plugins_.bond_laws;
  for (std::size_t l = 0; l < laws.size(); ++l) e += laws[l]->energy(world_.particles, world_.bonds[l]);
  if (plugins_.contact) e += plugins_.contact->energy(world_.particles, world_.contacts);
  for (auto* wl : plugins_.walls) e += wl->energy(world_, world_.time);
  return e;
}

}  // namespace fracdem
