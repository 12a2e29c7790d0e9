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
#include <cmath>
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

void save_particles(CheckpointWriter& w, const ParticleState& P) {
  w.put("particles/n", static_cast<std::uint64_t>(P.n));
  for (auto [name, col] : particle_columns(P)) put_if(w, std::string("particles/") + name, *col);
  for (auto [name, col] : rotation_columns(P)) put_if(w, std::string("particles/") + name, *col);
  put_if(w, "particles/vertex_x", P.vertex_x);
  put_if(w, "particles/vertex_y", P.vertex_y);
  w.put("particles/group", P.group);
  put_if(w, "particles/vertex_offset", P.vertex_offset);
}

void save_bonds(CheckpointWriter& w, const std::vector<BondTable>& tables) {
  for (std::size_t t = 0; t < tables.size(); ++t) {
    const BondTable& T = tables[t];
    const std::string pre = "bonds[" + std::to_string(t) + "]/";
    w.put(pre + "i", T.i);
    w.put(pre + "j", T.j);
    w.put(pre + "id", T.id);
    w.put(pre + "broken", T.broken);
    for (auto [name, col] : bond_columns(T)) put_if(w, pre + name, *col);
  }
}

void save_contacts(CheckpointWriter& w, const ContactTable& C) {
  w.put("contacts/i", C.i);
  w.put("contacts/j", C.j);
  w.put("contacts/dt", C.dt);
  for (auto [name, col] : contact_columns(C)) put_if(w, std::string("contacts/") + name, *col);
}

void save_breaks(CheckpointWriter& w, const std::vector<BreakEvent>& breaks) {
  std::vector<std::int64_t> bstep;
  std::vector<double> btime, bx, by;
  std::vector<std::uint64_t> belement;
  std::vector<std::uint32_t> btable, bbond;
  std::vector<std::uint8_t> bcause;
  std::vector<double> bstrain, bforce, bmacro;
  for (const auto& e : breaks) {
    bstep.push_back(e.step), btime.push_back(e.time), belement.push_back(e.element), btable.push_back(e.table);
    bbond.push_back(e.bond), bx.push_back(e.x), by.push_back(e.y), bcause.push_back(static_cast<std::uint8_t>(e.cause));
    bstrain.push_back(e.bond_strain), bforce.push_back(e.bond_force), bmacro.push_back(e.strain);
  }
  w.put("breaks/step", bstep);
  w.put("breaks/time", btime);
  w.put("breaks/element", belement);
  w.put("breaks/table", btable);
  w.put("breaks/bond", bbond);
  w.put("breaks/x", bx);
  w.put("breaks/y", by);
  w.put("breaks/cause", bcause);
  w.put("breaks/bond_strain", bstrain);
  w.put("breaks/bond_force", bforce);
  w.put("breaks/strain", bmacro);
}

// What differs between the checkpoint's scene and plugins and this run's: one
// line each, empty when the run may continue as the same run.
std::vector<std::string> differences(const CheckpointReader& r, const Scene& scene) {
  std::vector<std::string> differs;
  // Compared as sets: checkpoints before the family table listed the blocks in another order.
  auto was = lines(r.text("meta/plugins")), now = lines(plugin_list(scene));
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
  diff(comparable(YAML::Load(r.text("meta/scene"))), comparable(scene.resolved), "", scene_diff);
  for (auto& d : scene_diff) differs.push_back("scene " + d);
  return differs;
}

void restore_particles(CheckpointReader& r, ParticleState& P, const std::string& file) {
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
}

void restore_bonds(CheckpointReader& r, std::vector<BondTable>& tables, const std::string& file) {
  for (std::size_t t = 0; t < tables.size(); ++t) {
    BondTable& T = tables[t];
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
}

void restore_contacts(CheckpointReader& r, ContactTable& C, const ParticleState& P, const std::string& file) {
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
}

void restore_breaks(CheckpointReader& r, World& world, const std::string& file) {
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
  // Not in checkpoints of ABI 9 (whose restart the ABI check refuses, but --dry-run and tools read them).
  std::vector<double> bstrain(bstep.size(), 0.0), bforce(bstep.size(), 0.0), bmacro(bstep.size(), 0.0);
  if (r.has("breaks/bond_strain")) {
    r.get("breaks/bond_strain", bstrain, nb);
    r.get("breaks/bond_force", bforce, nb);
    r.get("breaks/strain", bmacro, nb);
  }
  const std::size_t capacity = world.breaks.capacity();
  world.breaks.clear();
  world.breaks.reserve(std::max<std::size_t>(capacity, bstep.size()));
  for (std::size_t k = 0; k < bstep.size(); ++k) {
    if (btable[k] >= world.bonds.size() || bbond[k] >= world.bonds[btable[k]].size())
      throw CheckpointError(file + ": break " + std::to_string(k) + " names a bond this scene does not have");
    world.breaks.push_back(BreakEvent{bstep[k], btime[k], belement[k], btable[k], bbond[k], bx[k], by[k],
                                      static_cast<BreakCause>(bcause[k]), bstrain[k], bforce[k], bmacro[k]});
  }
}

// The quasi-static driver's history of the load levels each load step relaxed at.
std::vector<std::vector<double>> read_until_history(CheckpointReader& r, const std::string& file) {
  std::vector<double> until;
  std::vector<std::uint64_t> until_sizes;
  r.get("run/until_sizes", until_sizes);
  r.get("run/until", until);
  std::vector<std::vector<double>> history;
  std::size_t at = 0;
  for (auto s : until_sizes) {
    if (s > until.size() - at) throw CheckpointError(file + ": corrupted run/until history");
    history.emplace_back(until.begin() + static_cast<long>(at), until.begin() + static_cast<long>(at + s));
    at += s;
  }
  return history;
}

}  // namespace

std::vector<CheckpointSection> Simulation::checkpoint() const {
  // The order of the sections is the file's layout: kept as it has always been.
  CheckpointWriter w;
  w.put_text("meta/fracdem", kVersion);
  w.put("meta/abi", static_cast<std::int64_t>(kAbiVersion));
  w.put_text("meta/plugins", plugin_list(scene_));
  w.put_text("meta/scene_file", scene_.file);
  w.put_text("meta/scene", emit_yaml(scene_.resolved));
  w.put("meta/seed", world_.seed);
  w.put("meta/step", world_.step);
  w.put("meta/time", world_.time);
  w.put("meta/dt", world_.dt);
  w.put("meta/time_origin", world_.time_origin);
  w.put("meta/step_origin", world_.step_origin);
  save_particles(w, world_.particles);
  save_bonds(w, world_.bonds);
  save_contacts(w, world_.contacts);
  if (const BroadPhase* bp = assembly_.broad_phase.get()) {
    w.prefix = "broad_phase/";
    bp->save(w);
    w.prefix.clear();
  }
  save_breaks(w, world_.breaks);
  save_run_state(w);
  for (const auto& [prefix, plugin] : plugins_.checkpointed()) {
    w.prefix = "plugin/" + prefix;
    plugin->save(w);
  }
  return std::move(w.sections);
}

// The drivers' and the recorder's counters, the stability estimate. A dynamic
// run writes the quasi-static driver's fields at their defaults: one layout for
// every checkpoint.
void Simulation::save_run_state(CheckpointWriter& w) const {
  static const QuasiStaticDriver::State kNoLoadSteps{};
  const QuasiStaticDriver::State& qs = qs_ ? qs_->state : kNoLoadSteps;
  const ModeEstimate& mode = health_.mode();
  w.put("run/load_time", clock_.load_time);
  w.put("run/load_step", qs.load_step);
  w.put("run/relax_steps", qs.relax_steps);
  w.put("run/relaxed", qs.relaxed);
  w.put("run/unrelaxed_steps", qs.unrelaxed_steps);
  w.put("run/in_relax", qs.in_relax);
  w.put("run/relax_breaks", static_cast<std::uint64_t>(qs.relax_breaks));
  w.put("run/relax_since_break", qs.relax_since_break);
  w.put("run/breaks_seen", static_cast<std::uint64_t>(stops_.state.breaks_seen));
  w.put("run/next_check", stops_.state.next_check);
  w.put("run/residual", forces_.residual());
  w.put("run/rejected_steps", pipeline_.rejected_steps());
  w.put("run/written", recorder_.state.written);
  w.put("run/recorded", recorder_.state.recorded);
  std::vector<double> until;
  std::vector<std::uint64_t> until_sizes;
  for (const auto& h : qs.until_history) until_sizes.push_back(h.size()), until.insert(until.end(), h.begin(), h.end());
  w.put("run/until_sizes", until_sizes);
  w.put("run/until", until);
  w.put("run/mode_omega_max", mode.omega_max);
  w.put("run/mode_particle", static_cast<std::uint64_t>(mode.particle));
  w.put("run/mode_rotation", mode.rotation);
  w.put("run/mode_x", mode.x);
  w.put("run/mode_y", mode.y);
  // FIRE's memory within the load step: only in runs that relax by FIRE, so
  // the checkpoints of every other run keep their layout byte for byte.
  if (qs_ && qs_->fire()) {
    w.put("run/fire_dt", qs.fire.dt);
    w.put("run/fire_alpha", qs.fire.alpha);
    w.put("run/fire_positive", qs.fire.positive);
    w.put("run/fire_steps", qs.fire.steps);
    w.put("run/fire_peak_force", qs.fire.peak_force);
  }
}

void Simulation::restore(const std::vector<CheckpointSection>& sections, const std::string& file, bool allow_changes) {
  CheckpointReader r(sections, file);
  const auto abi = r.scalar<std::int64_t>("meta/abi");
  if (abi != kAbiVersion)
    throw CheckpointError(file + ": written by fracdem " + r.text("meta/fracdem") + " (kernel ABI " +
                          std::to_string(abi) + "); this is fracdem " + kVersion + " (kernel ABI " +
                          std::to_string(kAbiVersion) + "): the state layout differs, the run cannot continue");
  const std::vector<std::string> differs = differences(r, scene_);
  if (!differs.empty() && !allow_changes) {
    std::string msg = file + ": the checkpoint was written by another scene or other plugins than this run's:";
    for (const auto& d : differs) msg += "\n  " + d;
    msg += "\n(stop and checkpoint may change; pass --allow-changes to restart anyway, at your own risk: the "
           "continued run is then not the run that wrote the checkpoint)";
    throw CheckpointError(msg);
  }
  for (const auto& d : differs) health_.warnings().push_back(file + ": restarting despite a change: " + d);

  // A valid checksum proves the file is as written, not that it was written
  // by fracdem: a hand-edited clock is refused before anything is applied.
  const auto step = r.scalar<std::int64_t>("meta/step");
  const auto time = r.scalar<double>("meta/time");
  const auto dt = r.scalar<double>("meta/dt");
  if (step < 0 || !std::isfinite(time) || time < 0 || !std::isfinite(dt) || !(dt > 0))
    throw CheckpointError(file + ": its clock is impossible (step " + std::to_string(step) + ", time " +
                          std::to_string(time) + ", dt " + std::to_string(dt) +
                          "): a step and time >= 0 and a finite dt > 0 are expected; the file was edited or damaged");
  restore_particles(r, world_.particles, file);
  restore_bonds(r, world_.bonds, file);
  restore_contacts(r, world_.contacts, world_.particles, file);
  if (BroadPhase* bp = assembly_.broad_phase.get()) {
    r.prefix = "broad_phase/";
    bp->restore(r, world_);
    r.prefix.clear();
  }
  restore_breaks(r, world_, file);
  world_.seed = r.scalar<std::uint64_t>("meta/seed");
  world_.step = step;
  world_.time = time;
  world_.dt = dt;
  // Checkpoints of format 2 before the clock had an origin: the clock continues from where it stands.
  world_.time_origin = r.has("meta/time_origin") ? r.scalar<double>("meta/time_origin") : time;
  world_.step_origin = r.has("meta/step_origin") ? r.scalar<std::int64_t>("meta/step_origin") : step;
  if (world_.step_origin < 0 || world_.step_origin > step || !std::isfinite(world_.time_origin))
    throw CheckpointError(file + ": its clock origin is impossible (step " + std::to_string(world_.step_origin) +
                          ", time " + std::to_string(world_.time_origin) + ", at step " + std::to_string(step) +
                          "); the file was edited or damaged");
  restore_run_state(r, file);

  // Bond energies are a function of the restored positions: recomputed, not stored.
  if (assembly_.bond_energies) pipeline_.evaluate_bond_energies();
  // The integrator sizes its buffers in init(); its restore() then fills them.
  plugins_.integrator->init(world_);
  for (const auto& [prefix, plugin] : plugins_.checkpointed()) {
    r.prefix = "plugin/" + prefix;
    plugin->restore(r);
  }
  r.prefix.clear();
  prepared_ = true;
  restarted_ = true;
  restart_file_ = file;
  restart_step_ = world_.step;
}

// The drivers' and the recorder's counters, the stability estimate.
void Simulation::restore_run_state(CheckpointReader& r, const std::string& file) {
  QuasiStaticDriver::State none;
  QuasiStaticDriver::State& qs = qs_ ? qs_->state : none;
  clock_.load_time = r.scalar<double>("run/load_time");
  qs.load_step = r.scalar<std::int64_t>("run/load_step");
  qs.relax_steps = r.scalar<std::int64_t>("run/relax_steps");
  qs.relaxed = r.scalar<bool>("run/relaxed");
  qs.unrelaxed_steps = r.scalar<std::int64_t>("run/unrelaxed_steps");
  qs.in_relax = r.scalar<bool>("run/in_relax");
  qs.relax_breaks = r.scalar<std::uint64_t>("run/relax_breaks");
  qs.relax_since_break = r.scalar<std::int64_t>("run/relax_since_break");
  qs.until_history = read_until_history(r, file);
  stops_.state.breaks_seen = r.scalar<std::uint64_t>("run/breaks_seen");
  stops_.state.next_check = r.scalar<std::int64_t>("run/next_check");
  forces_.set_residual(r.scalar<double>("run/residual"));
  pipeline_.set_rejected_steps(r.scalar<std::int64_t>("run/rejected_steps"));
  r.get("run/written", recorder_.state.written, static_cast<long long>(plugins_.outputs.size()));
  recorder_.state.recorded = r.scalar<std::int64_t>("run/recorded");
  ModeEstimate& mode = health_.mode();
  mode.omega_max = r.scalar<double>("run/mode_omega_max");
  mode.particle = r.scalar<std::uint64_t>("run/mode_particle");
  mode.rotation = r.scalar<bool>("run/mode_rotation");
  if (qs_ && qs_->fire()) {
    if (!r.has("run/fire_dt"))
      throw CheckpointError(file + ": the scene relaxes by FIRE, the checkpoint was written by a run that did not");
    qs.fire.dt = r.scalar<double>("run/fire_dt");
    qs.fire.alpha = r.scalar<double>("run/fire_alpha");
    qs.fire.positive = r.scalar<std::int64_t>("run/fire_positive");
    qs.fire.steps = r.scalar<std::int64_t>("run/fire_steps");
    qs.fire.peak_force = r.scalar<double>("run/fire_peak_force");
  }
  mode.x = r.scalar<double>("run/mode_x");
  mode.y = r.scalar<double>("run/mode_y");
}

}  // namespace fracdem
