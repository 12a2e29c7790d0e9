// Checkpoint and restart of a Simulation (docs/reliability.md): what a
// checkpoint holds, how it is checked against the scene that restarts it, and
// how the state goes back. The file format is checkpoint_file.cpp.
//
// The world is rebuilt from the scene first (the generator, the plugins'
// init(), the random thresholds: all functions of the scene and the seed);
// then every column that can change during a run is overwritten from the
// checkpoint, the plugins restore their own state, and the run goes on from
// the checkpoint's step. Forces of the last evaluation are part of the state
// (velocity Verlet kicks with them), so nothing is recomputed.

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <set>
#include <sstream>

#include "checkpoint_file.hpp"
#include "simulation.hpp"

namespace fracdem {

namespace fs = std::filesystem;

namespace {

// The scene as compared on restart: `stop` and `checkpoint` may change (run
// longer, checkpoint more often), nothing else.
YAML::Node comparable(const YAML::Node& resolved) {
  YAML::Node n = YAML::Clone(resolved);
  n.remove("stop");
  n.remove("checkpoint");
  return n;
}

std::string scalar_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(absent)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// Every path where a and b differ, "bonds[0].E: 1 -> 2".
void diff(const YAML::Node& a, const YAML::Node& b, const std::string& path, std::vector<std::string>& out) {
  if (out.size() >= 20) return;
  if (a.IsMap() && b.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : a) keys.insert(kv.first.as<std::string>());
    for (const auto& kv : b) keys.insert(kv.first.as<std::string>());
    for (const auto& k : keys) diff(a[k], b[k], path.empty() ? k : path + "." + k, out);
    return;
  }
  if (a.IsSequence() && b.IsSequence()) {
    for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k)
      diff(k < a.size() ? a[k] : YAML::Node(), k < b.size() ? b[k] : YAML::Node(), path + "[" + std::to_string(k) + "]",
           out);
    return;
  }
  const std::string x = scalar_text(a), y = scalar_text(b);
  if (x != y) out.push_back(path + ": " + x + " in the checkpoint, " + y + " now");
}

// One line per block of the scene, in the family table's order: where, which
// plugin, which version.
std::string plugin_list(const Scene& scene) {
  std::ostringstream os;
  for (const FamilyInfo& f : families())
    for (const Block& b : scene.of(f.id))
      os << b.path << " " << b.family << "/" << b.type << " " << b.plugin->descriptor->version << "\n";
  return os.str();
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The double columns a checkpoint carries, by section name: one list for
// checkpoint() and restore() alike (State and Table const or not).
template <class State>
auto particle_columns(State& P) {
  return std::array{std::pair{"x", &P.x},       std::pair{"y", &P.y},         std::pair{"x0", &P.x0},
                    std::pair{"y0", &P.y0},     std::pair{"vx", &P.vx},       std::pair{"vy", &P.vy},
                    std::pair{"fx", &P.fx},     std::pair{"fy", &P.fy},       std::pair{"mass", &P.mass},
                    std::pair{"inv_mass_x", &P.inv_mass_x}, std::pair{"inv_mass_y", &P.inv_mass_y},
                    std::pair{"radius", &P.radius}};
}
template <class State>
auto rotation_columns(State& P) {
  return std::array{std::pair{"theta", &P.theta},   std::pair{"theta0", &P.theta0},
                    std::pair{"omega", &P.omega},   std::pair{"torque", &P.torque},
                    std::pair{"inertia", &P.inertia}, std::pair{"inv_inertia", &P.inv_inertia}};
}
template <class Table>
auto bond_columns(Table& T) {
  return std::array{std::pair{"rest_length", &T.rest_length}, std::pair{"width", &T.width},
                    std::pair{"inclination", &T.inclination}, std::pair{"strain", &T.strain},
                    std::pair{"axial_force", &T.axial_force}, std::pair{"fxi", &T.fxi},
                    std::pair{"fyi", &T.fyi},                 std::pair{"phi_i", &T.phi_i},
                    std::pair{"phi_j", &T.phi_j},             std::pair{"ti", &T.ti},
                    std::pair{"tj", &T.tj},                   std::pair{"shear_force", &T.shear_force}};
}
template <class Table>
auto contact_columns(Table& C) {
  return std::array{std::pair{"overlap", &C.overlap}, std::pair{"normal_force", &C.normal_force},
                    std::pair{"fxi", &C.fxi},         std::pair{"fyi", &C.fyi},
                    std::pair{"ti", &C.ti},           std::pair{"tj", &C.tj},
                    std::pair{"slip", &C.slip}};
}

template <class T>
void put_if(CheckpointWriter& w, const std::string& name, const std::vector<T>& v) {
  if (!v.empty()) w.put(name, v);
}

}  // namespace

std::vector<std::pair<std::string, Plugin*>> Simulation::checkpointed_plugins() const {
  std::vector<std::pair<std::string, Plugin*>> out;
  for (const auto& e : plugins_)
    if (e.family->checkpointed) out.emplace_back(e.block->path + "/" + e.block->type + "/", e.plugin.get());
  return out;
}

std::vector<CheckpointSection> Simulation::checkpoint() const {
  CheckpointWriter w;
  const auto plugins = checkpointed_plugins();
  w.put_text("meta/fracdem", kVersion);
  w.put("meta/abi", static_cast<std::int64_t>(kAbiVersion));
  w.put_text("meta/plugins", plugin_list(scene_));
  w.put_text("meta/scene_file", scene_.file);
  w.put_text("meta/scene", emit_yaml(scene_.resolved));
  w.put("meta/seed", world_.seed);
  w.put("meta/step", world_.step);
  w.put("meta/time", world_.time);
  w.put("meta/dt", world_.dt);

  const auto& P = world_.particles;
  w.put("particles/n", static_cast<std::uint64_t>(P.n));
  for (auto [name, col] : particle_columns(P)) put_if(w, std::string("particles/") + name, *col);
  for (auto [name, col] : rotation_columns(P)) put_if(w, std::string("particles/") + name, *col);
  put_if(w, "particles/vertex_x", P.vertex_x);
  put_if(w, "particles/vertex_y", P.vertex_y);
  w.put("particles/group", P.group);
  put_if(w, "particles/vertex_offset", P.vertex_offset);

  for (std::size_t t = 0; t < world_.bonds.size(); ++t) {
    const BondTable& T = world_.bonds[t];
    const std::string pre = "bonds[" + std::to_string(t) + "]/";
    w.put(pre + "i", T.i);
    w.put(pre + "j", T.j);
    w.put(pre + "id", T.id);
    w.put(pre + "broken", T.broken);
    for (auto [name, col] : bond_columns(T)) put_if(w, pre + name, *col);
  }

  const ContactTable& C = world_.contacts;
  w.put("contacts/i", C.i);
  w.put("contacts/j", C.j);
  w.put("contacts/dt", C.dt);
  for (auto [name, col] : contact_columns(C)) put_if(w, std::string("contacts/") + name, *col);
  if (broad_phase_) {
    w.prefix = "broad_phase/";
    broad_phase_->save(w);
    w.prefix.clear();
  }

  std::vector<std::int64_t> bstep;
  std::vector<double> btime, bx, by;
  std::vector<std::uint64_t> belement;
  std::vector<std::uint32_t> btable, bbond;
  std::vector<std::uint8_t> bcause;
  for (const auto& e : world_.breaks) {
    bstep.push_back(e.step), btime.push_back(e.time), belement.push_back(e.element), btable.push_back(e.table);
    bbond.push_back(e.bond), bx.push_back(e.x), by.push_back(e.y), bcause.push_back(static_cast<std::uint8_t>(e.cause));
  }
  w.put("breaks/step", bstep);
  w.put("breaks/time", btime);
  w.put("breaks/element", belement);
  w.put("breaks/table", btable);
  w.put("breaks/bond", bbond);
  w.put("breaks/x", bx);
  w.put("breaks/y", by);
  w.put("breaks/cause", bcause);

  w.put("run/load_time", load_time_);
  w.put("run/load_step", load_step_);
  w.put("run/relax_steps", relax_steps_);
  w.put("run/relaxed", relaxed_);
  w.put("run/unrelaxed_steps", unrelaxed_steps_);
  w.put("run/in_relax", in_relax_);
  w.put("run/relax_breaks", static_cast<std::uint64_t>(relax_breaks_));
  w.put("run/relax_since_break", relax_since_break_);
  w.put("run/breaks_seen", static_cast<std::uint64_t>(breaks_seen_));
  w.put("run/next_check", next_check_);
  w.put("run/residual", residual_);
  w.put("run/rejected_steps", rejected_steps_);
  w.put("run/written", written_);
  w.put("run/recorded", recorded_);
  std::vector<double> until;
  std::vector<std::uint64_t> until_sizes;
  for (const auto& h : until_history_) until_sizes.push_back(h.size()), until.insert(until.end(), h.begin(), h.end());
  w.put("run/until_sizes", until_sizes);
  w.put("run/until", until);
  w.put("run/mode_omega_max", mode_.omega_max);
  w.put("run/mode_particle", static_cast<std::uint64_t>(mode_.particle));
  w.put("run/mode_rotation", mode_.rotation);
  w.put("run/mode_x", mode_.x);
  w.put("run/mode_y", mode_.y);

  for (const auto& [prefix, plugin] : plugins) {
    w.prefix = "plugin/" + prefix;
    plugin->save(w);
  }
  return std::move(w.sections);
}

void Simulation::restore(const std::vector<CheckpointSection>& sections, const std::string& file, bool allow_changes) {
  CheckpointReader r(sections, file);
  const auto plugins = checkpointed_plugins();
  const auto abi = r.scalar<std::int64_t>("meta/abi");
  if (abi != kAbiVersion)
    throw CheckpointError(file + ": written by fracdem " + r.text("meta/fracdem") + " (kernel ABI " +
                          std::to_string(abi) + "); this is fracdem " + kVersion + " (kernel ABI " +
                          std::to_string(kAbiVersion) + "): the state layout differs, the run cannot continue");
  std::vector<std::string> differs;
  {
    // Compared as sets: checkpoints before the family table listed the blocks in another order.
    auto was = lines(r.text("meta/plugins")), now = lines(plugin_list(scene_));
    std::sort(was.begin(), was.end());
    std::sort(now.begin(), now.end());
    std::vector<std::string> gone, added;
    std::set_difference(was.begin(), was.end(), now.begin(), now.end(), std::back_inserter(gone));
    std::set_difference(now.begin(), now.end(), was.begin(), was.end(), std::back_inserter(added));
    for (std::size_t k = 0; k < std::max(gone.size(), added.size()); ++k) {
      const std::string a = k < gone.size() ? gone[k] : "(none)", b = k < added.size() ? added[k] : "(none)";
      differs.push_back("plugin " + a + " in the checkpoint, " + b + " now");
    }
    std::vector<std::string> scene_diff;
    diff(comparable(YAML::Load(r.text("meta/scene"))), comparable(scene_.resolved), "", scene_diff);
    for (auto& d : scene_diff) differs.push_back("scene " + d);
  }
  if (!differs.empty() && !allow_changes) {
    std::string msg = file + ": the checkpoint was written by another scene or other plugins than this run's:";
    for (const auto& d : differs) msg += "\n  " + d;
    msg += "\n(stop and checkpoint may change; pass --allow-changes to restart anyway, at your own risk: the "
           "continued run is then not the run that wrote the checkpoint)";
    throw CheckpointError(msg);
  }
  for (const auto& d : differs) warnings_.push_back(file + ": restarting despite a change: " + d);

  auto& P = world_.particles;
  const auto n = r.scalar<std::uint64_t>("particles/n");
  if (n != P.n)
    throw CheckpointError(file + ": the checkpoint has " + std::to_string(n) + " particles, this scene builds " +
                          std::to_string(P.n));
  const long long np = static_cast<long long>(P.n);
  for (auto [name, col] : particle_columns(P)) r.get(std::string("particles/") + name, *col, np);
  if (P.has_rotations)
    for (auto [name, col] : rotation_columns(P)) r.get(std::string("particles/") + name, *col, np);
  r.get("particles/group", P.group, np);
  if (P.has_polygons) {
    r.get("particles/vertex_offset", P.vertex_offset, np + 1);
    r.get("particles/vertex_x", P.vertex_x, static_cast<long long>(P.vertex_offset.back()));
    r.get("particles/vertex_y", P.vertex_y, static_cast<long long>(P.vertex_offset.back()));
  }

  for (std::size_t t = 0; t < world_.bonds.size(); ++t) {
    BondTable& T = world_.bonds[t];
    const std::string pre = "bonds[" + std::to_string(t) + "]/";
    const long long m = static_cast<long long>(T.size());
    std::vector<std::uint32_t> i, j;
    r.get(pre + "i", i, m);
    r.get(pre + "j", j, m);
    if (i != T.i || j != T.j)
      throw CheckpointError(file + ": the bonds of table " + std::to_string(t) +
                            " join other particles than this scene's (another model)");
    r.get(pre + "id", T.id, m);
    r.get(pre + "broken", T.broken, m);
    for (auto [name, col] : bond_columns(T))
      if (!col->empty()) r.get(pre + name, *col, m);
  }

  ContactTable& C = world_.contacts;
  std::vector<std::uint32_t> ci, cj;
  r.get("contacts/i", ci);
  r.get("contacts/j", cj, static_cast<long long>(ci.size()));
  for (std::size_t k = 0; k < ci.size(); ++k)
    if (ci[k] >= P.n || cj[k] >= P.n)
      throw CheckpointError(file + ": contact pair " + std::to_string(k) + " names a particle beyond the " +
                            std::to_string(P.n) + " of the scene");
  C.begin_rebuild();
  C.i = ci;
  C.j = cj;
  C.finalize(P.n, P.has_rotations);  // the gather lists; the slots come next
  C.dt = r.scalar<double>("contacts/dt");
  const long long mc = static_cast<long long>(C.size());
  for (auto [name, col] : contact_columns(C))
    if (!col->empty()) r.get(std::string("contacts/") + name, *col, mc);  // sized by finalize()
  if (broad_phase_) {
    r.prefix = "broad_phase/";
    broad_phase_->restore(r, world_);
    r.prefix.clear();
  }

  std::vector<std::int64_t> bstep;
  std::vector<double> btime, bx, by;
  std::vector<std::uint64_t> belement;
  std::vector<std::uint32_t> btable, bbond;
  std::vector<std::uint8_t> bcause;
  r.get("breaks/step", bstep);
  const long long nb = static_cast<long long>(bstep.size());
  r.get("breaks/time", btime, nb);
  r.get("breaks/element", belement, nb);
  r.get("breaks/table", btable, nb);
  r.get("breaks/bond", bbond, nb);
  r.get("breaks/x", bx, nb);
  r.get("breaks/y", by, nb);
  r.get("breaks/cause", bcause, nb);
  const std::size_t capacity = world_.breaks.capacity();
  world_.breaks.clear();
  world_.breaks.reserve(std::max<std::size_t>(capacity, bstep.size()));
  for (std::size_t k = 0; k < bstep.size(); ++k) {
    if (btable[k] >= world_.bonds.size() || bbond[k] >= world_.bonds[btable[k]].size())
      throw CheckpointError(file + ": break " + std::to_string(k) + " names a bond this scene does not have");
    world_.breaks.push_back(BreakEvent{bstep[k], btime[k], belement[k], btable[k], bbond[k], bx[k], by[k],
                                       static_cast<BreakCause>(bcause[k])});
  }

  world_.seed = r.scalar<std::uint64_t>("meta/seed");
  world_.step = r.scalar<std::int64_t>("meta/step");
  world_.time = r.scalar<double>("meta/time");
  world_.dt = r.scalar<double>("meta/dt");
  load_time_ = r.scalar<double>("run/load_time");
  load_step_ = r.scalar<std::int64_t>("run/load_step");
  relax_steps_ = r.scalar<std::int64_t>("run/relax_steps");
  relaxed_ = r.scalar<bool>("run/relaxed");
  unrelaxed_steps_ = r.scalar<std::int64_t>("run/unrelaxed_steps");
  in_relax_ = r.scalar<bool>("run/in_relax");
  relax_breaks_ = r.scalar<std::uint64_t>("run/relax_breaks");
  relax_since_break_ = r.scalar<std::int64_t>("run/relax_since_break");
  breaks_seen_ = r.scalar<std::uint64_t>("run/breaks_seen");
  next_check_ = r.scalar<std::int64_t>("run/next_check");
  residual_ = r.scalar<double>("run/residual");
  rejected_steps_ = r.scalar<std::int64_t>("run/rejected_steps");
  r.get("run/written", written_, static_cast<long long>(outputs_.size()));
  recorded_ = r.scalar<std::int64_t>("run/recorded");
  std::vector<double> until;
  std::vector<std::uint64_t> until_sizes;
  r.get("run/until_sizes", until_sizes);
  r.get("run/until", until);
  until_history_.clear();
  std::size_t at = 0;
  for (auto s : until_sizes) {
    if (s > until.size() - at) throw CheckpointError(file + ": corrupted run/until history");
    until_history_.emplace_back(until.begin() + static_cast<long>(at), until.begin() + static_cast<long>(at + s));
    at += s;
  }
  mode_.omega_max = r.scalar<double>("run/mode_omega_max");
  mode_.particle = r.scalar<std::uint64_t>("run/mode_particle");
  mode_.rotation = r.scalar<bool>("run/mode_rotation");
  mode_.x = r.scalar<double>("run/mode_x");
  mode_.y = r.scalar<double>("run/mode_y");

  // The integrator sizes its buffers in init(); its restore() then fills them.
  integrator_->init(world_);
  for (const auto& [prefix, plugin] : plugins) {
    r.prefix = "plugin/" + prefix;
    plugin->restore(r);
  }
  r.prefix.clear();
  prepared_ = true;
  restarted_ = true;
  restart_file_ = file;
  restart_step_ = world_.step;
}

void Simulation::write_checkpoint() {
  if (checkpoint_dir_.empty() || last_checkpoint_ == world_.step) return;
  fs::create_directories(checkpoint_dir_);
  char name[64];
  std::snprintf(name, sizeof name, "step_%012lld.fdc", static_cast<long long>(world_.step));
  write_checkpoint_file(checkpoint_dir_ + "/" + name, checkpoint());
  last_checkpoint_ = world_.step;
  // Keep the newest `keep`: names sort by step.
  std::vector<fs::path> all;
  std::error_code ec;
  for (fs::directory_iterator it(checkpoint_dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.rfind("step_", 0) == 0 && it->path().extension() == ".fdc") all.push_back(it->path());
  }
  std::sort(all.begin(), all.end());
  for (std::size_t k = 0; k + static_cast<std::size_t>(checkpoint_keep_) < all.size(); ++k) fs::remove(all[k], ec);
}

}  // namespace fracdem
