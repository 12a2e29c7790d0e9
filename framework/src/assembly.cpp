// Stage I of Wittel et al. Table 1: the world from a validated scene. The generator
// makes the particles and candidate bonds; the kernel checks them, keeps the
// rotational columns only when a plugin needs them, hands every generated bond
// family to exactly one bond law, and runs every plugin's set-up in the family
// table's order. Every error is a BuildError located at the block at fault.

#include "assembly.hpp"

#include <algorithm>
#include <cmath>

#include "build_error.hpp"
#include "model_check.hpp"
#include "resources.hpp"

namespace fracdem {

namespace {

// Generates the model into the world; returns whether the scene integrates rotations.
bool generate(const Scene& scene, PluginSet& ps, World& world, GeneratedModel& model) {
  std::string who;
  bool rotations = ps.need_rotations(&who);
  if (rotations && !ps.integrator->integrates_rotations()) {
    fail(scene.integrator(), ".type", "integrator '" + scene.integrator().type +
                                           "' has no rotational degrees of freedom, but " + who + " needs them");
  }

  // Before generate() allocates anything: a scene too large for the machine
  // fails here, with the estimate, not with an out-of-memory kill later.
  if (const std::string too_large = check_model_size(ps.generator->estimate(), {rotations, ps.contact != nullptr});
      !too_large.empty())
    fail(scene.model(), "", too_large);
  located(scene.model(), [&] { ps.generator->generate(world.seed, model); });
  world.particles = std::move(model.particles);
  if (world.particles.has_polygons && !ps.walls.empty() && !rotations) {
    // A wall pushes a polygon at the overlap centroid, off its centre: moments.
    if (!ps.integrator->integrates_rotations())
      fail(scene.integrator(), ".type", "integrator '" + scene.integrator().type +
                                           "' has no rotational degrees of freedom, but the walls of this scene "
                                           "push polygon particles off their centres");
    rotations = true;
  }
  if (rotations && !world.particles.has_rotations)
    fail(scene.model(), "", "a plugin of this scene needs rotational degrees of freedom, but generator '" +
                               scene.model().type + "' gives its particles no moment of inertia");
  if (!rotations && world.particles.has_rotations) {
    // Nobody needs rotations: drop the columns, so no stage touches them.
    auto& Q = world.particles;
    Q.has_rotations = false;
    for (auto* c : {&Q.theta, &Q.theta0, &Q.omega, &Q.torque, &Q.inertia, &Q.inv_inertia}) std::vector<double>().swap(*c);
  }
  return rotations;
}

// Reference positions, inverse masses, polygon offsets, groups and sections.
void complete_particles(const Scene& scene, World& world, const GeneratedModel& model, bool rotations) {
  auto& P = world.particles;
  if (P.has_polygons) {
    // Particles after the last polygon are disks: complete their offsets.
    if (P.vertex_offset.size() != P.n + 1)
      fail(scene.model(), "", "generator '" + scene.model().type + "' left the polygon offsets unsized");
    for (std::size_t q = 1; q <= P.n; ++q) P.vertex_offset[q] = std::max(P.vertex_offset[q], P.vertex_offset[q - 1]);
    if (P.vertex_offset[P.n] != P.vertex_x.size() || P.vertex_y.size() != P.vertex_x.size())
      fail(scene.model(), "", "generator '" + scene.model().type + "' stored inconsistent polygon vertices");
  }
  P.x0 = P.x;
  P.y0 = P.y;
  if (rotations) P.theta0 = P.theta;
  check_particles(scene, P);  // masses, radii, inertias usable, no two particles at one place
  for (std::size_t p = 0; p < P.n; ++p) {
    P.inv_mass_x[p] = P.inv_mass_y[p] = 1.0 / P.mass[p];
    if (rotations) P.inv_inertia[p] = P.inertia[p] > 0 ? 1.0 / P.inertia[p] : 0.0;
  }
  world.section_x = model.section_x;
  world.section_y = model.section_y;
  if (model.group_names.size() > 32)
    fail(scene.model(), "", "generator '" + scene.model().type + "' names " + std::to_string(model.group_names.size()) +
                               " particle groups; the group flags hold 32");
  world.group_names = model.group_names;
}

// Hands each generated bond family to exactly one bond law and fills the bond
// tables; returns the generated bonds no law took (a scene without bond laws).
std::size_t assign_bonds(const Scene& scene, PluginSet& ps, World& world, GeneratedModel& model, bool rotations) {
  auto& P = world.particles;
  std::size_t dropped = 0;
  // Assign each generated bond family to exactly one bond law.
  std::vector<int> law_of_family(model.families.size(), -1);
  for (std::size_t l = 0; l < scene.bonds().size(); ++l) {
    const auto& fam = scene.bonds()[l].bond_family;
    if (fam.empty()) {
      if (scene.bonds().size() > 1)
        fail(scene.bonds()[l], "", "with several bond laws each needs 'family:' naming the bonds it takes; the model makes: " +
                                      join(model.families));
      std::fill(law_of_family.begin(), law_of_family.end(), static_cast<int>(l));
      continue;
    }
    auto it = std::find(model.families.begin(), model.families.end(), fam);
    if (it == model.families.end())
      fail(scene.bonds()[l], ".family", "the model makes no bond family '" + fam + "'; it makes: " + join(model.families));
    const std::size_t f = it - model.families.begin();
    if (law_of_family[f] >= 0)
      fail(scene.bonds()[l], ".family", "family '" + fam + "' already goes to " + scene.bonds()[law_of_family[f]].path);
    law_of_family[f] = static_cast<int>(l);
  }
  world.bonds.resize(ps.bond_laws.size());
  for (std::size_t l = 0; l < ps.bond_laws.size(); ++l) {
    world.bonds[l].law = ps.bond_names[l];
    world.bonds[l].family = scene.bonds()[l].bond_family;
  }
  // A scene without bond laws takes none of the generated bonds (loose particles).
  if (ps.bond_laws.empty()) {
    dropped = model.bonds.size();
    model.bonds.clear();
  }
  for (std::size_t k = 0; k < model.bonds.size(); ++k) {
    const auto& gb = model.bonds[k];
    const int l = law_of_family[gb.family];
    if (l < 0)
      fail(scene.model(), "", "the model makes bonds of family '" + model.families[gb.family] +
                                 "' but no bond law takes them: add a bond block with 'family: " +
                                 model.families[gb.family] + "'");
    const double dx = P.x[gb.j] - P.x[gb.i], dy = P.y[gb.j] - P.y[gb.i];
    auto& tab = world.bonds[l];
    // Widths: all bonds of a table or none (the law then uses its own section).
    const bool first = tab.size() == 0;
    if (first && gb.width > 0) tab.width.reserve(model.bonds.size());
    if (!first && (gb.width > 0) != !tab.width.empty())
      fail(scene.model(), "", "generator '" + scene.model().type + "' gave a width to some bonds of family '" +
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
  for (std::size_t l = 0; l < ps.bond_laws.size(); ++l) {
    auto& inc = world.bonds[l].inclination;
    if (!inc.empty()) inc.resize(world.bonds[l].size(), 0.0);  // bonds after the last inclined one
    world.bonds[l].finalize(P.n, rotations);
    located(scene.bonds()[l], [&] { ps.bond_laws[l]->init(world, world.bonds[l]); });
    total += world.bonds[l].size();
  }
  world.breaks.reserve(total);
  return dropped;
}

// Every other plugin's set-up, in the order the kernel has always called them;
// the broad phase for a scene with a contact law.
void init_plugins(const Scene& scene, PluginSet& ps, World& world, Assembly& a) {
  auto& P = world.particles;
  for (std::size_t k = 0; k < ps.fracture.size(); ++k) located(scene.fracture()[k], [&] { ps.fracture[k]->init(world); });
  for (std::size_t k = 0; k < ps.loadings.size(); ++k) located(scene.loading()[k], [&] { ps.loadings[k]->init(world); });
  if (ps.damping) located(*scene.damping(), [&] { ps.damping->init(world); });
  if (ps.contact) {
    located(scene.contacts()[0], [&] { ps.contact->init(world); });
    double rmax = 0;
    for (double r : P.radius) rmax = std::max(rmax, r);
    const double skin = scene.neighbors && scene.neighbors->has("skin") ? scene.neighbors->number("skin")
                                                                          : 0.2 * rmax;
    if (!(skin > 0)) fail(scene.contacts()[0], "", "particles have no radius: the broad phase needs radii > 0");
    a.broad_phase = std::make_unique<BroadPhase>(skin);
  }
  for (std::size_t k = 0; k < ps.walls.size(); ++k) located(scene.walls()[k], [&] { ps.walls[k]->init(world); });
  world.dt = ps.integrator->initial_dt();
  for (std::size_t k = 0; k < ps.analyses.size(); ++k) located(scene.analyses()[k], [&] { ps.analyses[k]->init(world); });
}

// Needs beyond rotations: bond energies, which every bond law must give.
bool need_bond_energies(const Scene& scene, const PluginSet& ps, World& world) {
  std::string who;
  for (const auto& e : ps.all())
    if (e.plugin->needs().bond_energies) who += (who.empty() ? "" : ", ") + e.block->path + " (" + e.block->type + ")";
  if (who.empty()) return false;
  for (std::size_t l = 0; l < ps.bond_laws.size(); ++l) {
    if (!ps.bond_laws[l]->gives_bond_energies())
      fail(scene.bonds()[l], "", "bond law '" + scene.bonds()[l].type + "' gives no energy per bond, but " + who +
                                     " needs bond energies (BondLaw::gives_bond_energies)");
    world.bonds[l].energy.assign(world.bonds[l].size(), 0.0);
  }
  return true;
}

}  // namespace

Assembly assemble(const Scene& scene, PluginSet& ps, World& world) {
  Assembly a;
  world.seed = scene.seed;
  GeneratedModel model;
  a.rotations = generate(scene, ps, world, model);
  complete_particles(scene, world, model, a.rotations);
  a.dropped_bonds = assign_bonds(scene, ps, world, model, a.rotations);
  check_bonds(scene, world);  // rest lengths usable
  a.bond_energies = need_bond_energies(scene, ps, world);
  init_plugins(scene, ps, world, a);
  return a;
}

}  // namespace fracdem
