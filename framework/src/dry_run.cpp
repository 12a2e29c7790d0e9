// What a built scene says about itself: the --dry-run text and run.json.

#include <omp.h>

#include <sstream>

#include "json.hpp"
#include "simulation.hpp"

namespace fracdem {

std::string Simulation::describe_pipeline() const {
  std::ostringstream os;
  const auto& P = world_.particles;
  std::size_t bonds = 0;
  for (auto& t : world_.bonds) bonds += t.size();
  os << "scene: " << scene_.file << "\n";
  os << "model: " << scene_.model().type << " (" << scene_.model().plugin->library << "): " << P.n << " particles, "
     << bonds << " bonds\n";
  for (std::size_t l = 0; l < world_.bonds.size(); ++l)
    os << "  bond table " << l << ": " << plugins_.bond_names[l] << ", " << world_.bonds[l].size() << " bonds"
       << (world_.bonds[l].family.empty() ? "" : " (family " + world_.bonds[l].family + ")") << "\n";
  if (assembly_.dropped_bonds > 0)
    os << "  " << assembly_.dropped_bonds << " generated bonds not used: the scene has no bond law (loose particles)\n";
  // Every family of the table, with the scene's blocks of it.
  os << "plugins by family:\n";
  for (const FamilyInfo& f : families()) {
    std::string names;
    for (const auto& e : plugins_.all())
      if (e.family == &f) names += (names.empty() ? "" : ", ") + e.block->path + " " + e.block->type;
    os << "  " << f.name << " (" << f.scene_key << "): " << (names.empty() ? "none" : names) << "\n";
  }
  if (plugins_.contact)
    os << "  contacts: " << scene_.contacts()[0].type << ", " << world_.contacts.size()
       << " candidate pairs at the first build\n";
  os << "pipeline (seed Table 1), one call per plugin per step:\n";
  for (auto& s : pipeline_.stages())
    if (s.run) os << "  " << s.name << ": " << s.detail << "\n";  // VI and VII below, with what they do
  os << "  VI updates: stop conditions";
  if (scene_.stop.boolean("broken_in_two")) os << ", connectivity (broken_in_two)";
  if (forces_.tracks_residual()) os << ", static equilibrium (residual_force " << scene_.stop.number("residual_force") << ")";
  os << "\n";
  if (qs_) {
    const Params& q = *scene_.quasi_static;
    os << "  quasi-static driver: strain steps of " << q.number("strain_step") << " to " << q.number("max_strain")
       << " (load time " << qs_->load_time_per_step() << " per step), relaxed when E_kin <= "
       << q.number("kinetic_energy_ratio") << " E_pot after " << q.integer("quiet_steps") << " steps without a break"
       << (q.boolean("affine") ? ", affine increments" : "") << "\n";
  }
  for (std::size_t k = 0; k < plugins_.analyses.size(); ++k)
    os << "  analysis: " << scene_.analyses()[k].type << " (" << scene_.analyses()[k].plugin->library << "): "
       << join(measure_.analysis_columns()[k]) << "\n";
  if (!plugins_.outputs.empty()) {
    os << "  VII observe:";
    for (std::size_t k = 0; k < plugins_.outputs.size(); ++k)
      os << (k ? "," : "") << " " << scene_.output()[k].type << " every " << plugins_.outputs[k]->every()
         << (qs_ ? " load steps" : "");
    os << "\n";
  } else {
    os << "  (no output stage: the scene asks for none)\n";
  }
  os << "not in the pipeline:";
  if (scene_.contacts().empty()) os << " contact detection (no contact law);";
  if (!forces_.gravity()) os << " gravity;";
  if (plugins_.fracture.empty()) os << " fracture criterion (no fracture law);";
  if (plugins_.loadings.empty()) os << " boundary conditions (no loading);";
  os << "\n";
  os << "state columns: x y x0 y0 vx vy fx fy mass inv_mass_x inv_mass_y radius group";
  if (P.has_rotations) os << " theta theta0 omega torque inertia inv_inertia";
  os << "\n";
  os << "rotational degrees of freedom: "
     << (P.has_rotations ? "integrated (a plugin needs them)" : "not integrated (no plugin needs them)") << "\n";
  os << "bond columns: i j id rest_length broken strain axial_force fxi fyi"
     << (P.has_rotations ? " phi_i phi_j ti tj shear_force" : "") << "\n";
  os << "time step: " << world_.dt << " (" << scene_.integrator().type << ")";
  if (prepared_ && health_.mode().omega_max > 0)
    os << "; omega_max dt = " << health_.mode().omega_max * world_.dt << "; " << health_.describe_mode("critical time step");
  else if (prepared_)
    os << "; no stiff element at the initial state (no critical time step)";
  os << "\n";
  if (P.has_polygons) os << "polygon columns: vertex_offset vertex_x vertex_y (" << P.vertex_x.size() << " vertices)\n";
  if (measure_.strain_loading() >= 0)
    os << "strain: imposed by " << scene_.loading()[measure_.strain_loading()].path << " (" << scene_.loading()[measure_.strain_loading()].type
       << "); stress: its work-conjugate reaction over the volume " << world_.section_x * world_.section_y << "\n";
  else if (measure_.low_group() >= 0)
    os << "strain: loading groups " << scene_.loading()[measure_.low_group()].path << " and " << scene_.loading()[measure_.high_group()].path
       << " along " << (measure_.axis() ? "y" : "x") << ", gauge length " << measure_.gauge_length() << "\n";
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
  if (forces_.tracks_residual()) os << ",\n  \"residual_force\": " << json_number(forces_.residual());
  if (restarted_)
    os << ",\n  \"restarted_from\": " << json_string(restart_file_) << ",\n  \"restart_step\": " << restart_step_;
  if (recorder_.last_checkpoint() >= 0) os << ",\n  \"last_checkpoint_step\": " << recorder_.last_checkpoint();
  os << ",\n  \"plugins\": [";
  bool first = true;
  for (const auto& e : plugins_.all()) {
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

}  // namespace fracdem
