// What a built scene says about itself: the --dry-run text and run.json.

#include <omp.h>

#include <algorithm>
#include <sstream>

#include "fracdem/revision.hpp"
#include "fracdem/run_log.hpp"
#include "fracdem/version.hpp"

#include "json.hpp"
#include "simulation.hpp"
#include "stage.hpp"
#include "stop_conditions.hpp"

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
  os << "pipeline (Wittel et al. Table 1), one call per plugin per step:\n";
  for (auto& s : pipeline_.stages())
    if (s.run) os << "  " << s.name << ": " << s.detail << "\n";  // VI and VII below, with what they do
  os << "  VI updates: stop conditions";
  if (scene_.stop.boolean("broken_in_two")) os << ", connectivity (broken_in_two)";
  if (scene_.stop.has("residual_force")) os << ", static equilibrium (residual_force " << scene_.stop.number("residual_force") << ")";
  os << "\n";
  if (qs_) {
    const Params& q = *scene_.quasi_static;
    if (steps_by_one_break(q)) {
      os << "  quasi-static driver: one_break, from break event to break event to " << q.number("max_strain")
         << " (exact linear statics, the most critical element first)\n";
    } else if (qs_->fire()) {
      os << "  quasi-static driver: strain steps of " << q.number("strain_step") << " to " << q.number("max_strain")
         << " (load time " << qs_->load_time_per_step() << " per step), relaxed by FIRE until the force residual <= "
         << (q.has("force_tolerance") ? q.number("force_tolerance") : 1e-6)
         << " of the force scale, bonds broken at equilibrium"
         << (qs_->proportional() ? ", proportional predictor" : (q.boolean("affine") ? ", affine increments" : ""))
         << "\n";
    } else {
      os << "  quasi-static driver: strain steps of " << q.number("strain_step") << " to " << q.number("max_strain")
         << " (load time " << qs_->load_time_per_step() << " per step), relaxed when E_kin <= "
         << q.number("kinetic_energy_ratio") << " E_pot after " << q.integer("quiet_steps") << " steps without a break"
         << (q.boolean("affine") ? ", affine increments" : "")
         << (qs_->proportional() ? ", proportional predictor" : "") << "\n";
    }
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

// run.json (docs/user-guide.md "run.json"): written when the run starts
// ("running"), and at its end; ensembles and the Python readers parse it.
std::string Simulation::run_json(const RunResult* r, double wall, const std::string& status) const {
  using J = nlohmann::ordered_json;
  J j;
  j["fracdem_version"] = kVersion;
  j["abi_version"] = kAbiVersion;
  j["source_revision"] = source_revision();
  j["status"] = status;
  if (r) {
    j["stop_reason"] = r->stop_reason;
    j["exit_reason"] = exit_reason(static_cast<int>(r->status), r->stop_reason);
  }
  j["scene_file"] = scene_.file;
  j["seed"] = world_.seed;
  j["threads"] = omp_get_max_threads();
  j["particles"] = world_.particles.n;
  j["steps"] = world_.step;
  j["time"] = world_.time;
  j["wall_seconds"] = wall;
  j["steps_per_second"] = wall > 0 ? world_.step / wall : 0.0;
  j["broken_bonds"] = world_.broken_count();
  if (forces_.tracks_residual()) j["residual_force"] = forces_.residual();
  if (restarted_) {
    j["restarted_from"] = restart_file_;
    j["restart_step"] = restart_step_;
  }
  if (recorder_.last_checkpoint() >= 0) j["last_checkpoint_step"] = recorder_.last_checkpoint();
  j["started"] = started_.empty() ? utc_now() : started_;
  if (!ended_.empty()) j["ended"] = ended_;
  j["host"] = host_name();
  j["command_line"] = run_log_ ? run_log_->command_line() : process_command_line();
  // The kernel's own warnings (the time step, unsaved history), then the run's.
  J warnings = J::array();
  for (const auto& w : health_.warnings()) warnings.push_back(w);
  if (run_log_)
    for (const auto& w : run_log_->warnings())
      if (std::find(health_.warnings().begin(), health_.warnings().end(), w) == health_.warnings().end())
        warnings.push_back(w);
  j["warnings"] = warnings;
  J plugins = J::array(), analyses = J::array();
  auto entry = [](const Block& b) {
    return J{{"family", b.family}, {"name", b.type}, {"version", b.plugin->descriptor->version},
             {"library", b.plugin->library}};
  };
  for (const auto& e : plugins_.all())
    if (e.family->in_run_json) plugins.push_back(entry(*e.block));
  for (const Block& b : scene_.analyses()) analyses.push_back(entry(b));
  j["plugins"] = plugins;
  j["analyses"] = analyses;
  if (profiled_ && r) {
    // What --profile prints: seconds per stage, stage III's parts under "parts".
    J stages = J::array();
    for (const Stage& s : pipeline_.stages()) {
      J st = {{"stage", s.name}, {"seconds", s.seconds}, {"detail", s.detail}};
      if (s.name == "III forces" && forces_.parts().size() >= 2) {
        J parts = J::array();
        for (const Stage& p : forces_.parts()) parts.push_back({{"part", p.name}, {"seconds", p.seconds}, {"detail", p.detail}});
        st["parts"] = parts;
      }
      stages.push_back(st);
    }
    j["profile"] = {{"steps", world_.step}, {"wall_seconds", wall}, {"stages", stages}};
  }
  j["scene"] = yaml_to_json(scene_.resolved);
  // Invalid UTF-8 in a path or a message is replaced, never a reason for run.json not to be written.
  return j.dump(2, ' ', false, J::error_handler_t::replace) + "\n";
}

}  // namespace fracdem
