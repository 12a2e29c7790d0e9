// The public driver API (fracdem/session.hpp) over the kernel's Simulation.

#include "fracdem/session.hpp"

#include <algorithm>
#include <cmath>

#include <array>
#include <utility>

#include "checkpoint_file.hpp"
#include "fracdem/output_file.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace fracdem {

// A checked scene owns the catalog its blocks point into (the plugin
// libraries stay loaded as long as any session of the scene lives).
struct CheckedScene::Impl {
  mutable PluginCatalog catalog;  // a session may load further plugins lazily
  Scene scene;
};

namespace {

std::vector<SceneIssue> issues_of(const Diagnostics& diag) {
  std::vector<SceneIssue> out;
  for (const auto& d : diag.items()) out.push_back({d.where.file, d.where.line, d.where.column, d.path, d.message});
  return out;
}

template <class Load>
CheckedScene checked(const std::string& name, Load&& load) {
  auto impl = std::make_shared<CheckedScene::Impl>();
  Diagnostics diag;
  impl->scene = load(impl->catalog, diag);
  if (!diag.empty()) throw SceneError(name, issues_of(diag));
  return CheckedScene(std::move(impl));
}

}  // namespace

std::string SceneIssue::text() const { return Diagnostic{Location{file, line, column}, key, message}.format(); }

static std::string issue_lines(const std::vector<SceneIssue>& issues) {
  std::string s;
  for (const auto& i : issues) {
    if (!s.empty()) s += '\n';
    s += i.text();
  }
  return s;
}

SceneError::SceneError(std::string file, std::vector<SceneIssue> issues)
    : std::runtime_error(issue_lines(issues)), file_(std::move(file)), issues_(std::move(issues)) {}

CheckedScene CheckedScene::from_file(const std::string& path, const LoadOptions& opts) {
  return checked(path, [&](PluginCatalog& c, Diagnostics& d) { return load_scene(path, opts, c, d); });
}

CheckedScene CheckedScene::from_text(const std::string& text, const std::string& name, const LoadOptions& opts) {
  return checked(name, [&](PluginCatalog& c, Diagnostics& d) { return load_scene_text(text, name, opts, c, d); });
}

CheckedScene CheckedScene::from_value(const SceneValue& value, const std::string& name, const LoadOptions& opts) {
  return checked(name, [&](PluginCatalog& c, Diagnostics& d) {
    return load_scene_yaml(scene_value_to_yaml(value), name, opts, c, d);
  });
}

const std::string& CheckedScene::file() const { return impl_->scene.file; }
std::uint64_t CheckedScene::seed() const { return impl_->scene.seed; }
bool CheckedScene::quasi_static() const { return impl_->scene.quasi_static.has_value(); }
std::string CheckedScene::resolved_yaml() const { return emit_yaml(impl_->scene.resolved); }
std::string CheckedScene::resolved_yaml(std::uint64_t seed) const {
  YAML::Node n = YAML::Clone(impl_->scene.resolved);
  n["seed"] = seed;
  return emit_yaml(n);
}

CheckpointFile read_checkpoint(const std::string& path) {
  CheckpointFile f;
  f.path = path;
  f.sections = read_checkpoint_file(path);
  const CheckpointReader in(f.sections, path);
  f.scene_text = in.text("meta/scene");
  f.scene_file = in.text("meta/scene_file");
  return f;
}

void write_checkpoint(const std::string& path, const std::vector<CheckpointSection>& sections) {
  write_checkpoint_file(path, sections);
}

Session::Session(const CheckedScene& scene) : scene_(scene) {
  const CheckedScene::Impl& impl = *scene_.impl();
  sim_ = std::make_unique<Simulation>(impl.scene, impl.catalog);
}

Session::~Session() {
  // Leave complete files behind, as a run does on every exit; a failure to
  // write run.json here has nobody left to tell.
  try {
    if (outputs_open_) close_outputs();
  } catch (...) {
  }
}

Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

void Session::require_prepared(const char* what) const {
  if (!sim_->prepared())
    throw SessionError(std::string("Session::") + what + " before prepare(): call prepare() first (it applies the "
                                                         "boundary conditions and evaluates the initial forces)");
}

void Session::prepare() { sim_->prepare(); }

void Session::add_analysis(std::unique_ptr<Analysis> analysis) {
  if (sim_->prepared())
    throw SessionError("Session::add_analysis after prepare(): add analyses to a freshly built session");
  sim_->add_analysis(std::move(analysis));
}
bool Session::prepared() const { return sim_->prepared(); }

void Session::step(std::int64_t n) {
  require_prepared("step()");
  if (n < 0) throw SessionError("Session::step(" + std::to_string(n) + "): the number of steps cannot be negative");
  // The same guard the run's driver keeps: a blown-up state stops with the
  // step and the particle, checked every 16 steps and after the last.
  for (std::int64_t k = 1; k <= n; ++k) {
    sim_->step();
    if (k % 16 == 0 || k == n) sim_->check_health();
  }
}

std::int64_t Session::step_until(const std::function<bool(const Session&)>& stop, std::int64_t max_steps) {
  require_prepared("step_until()");
  std::int64_t k = 0;
  while (k < max_steps) {
    sim_->step();
    ++k;
    if (k % 16 == 0) sim_->check_health();
    if (stop(*this)) break;
  }
  sim_->check_health();
  return k;
}

RunResult Session::run(const RunSettings& settings) {
  if (outputs_open_)
    throw SessionError("Session::run() while outputs opened by open_outputs() are open: close_outputs() first");
  return sim_->run(settings);
}

const World& Session::world() const { return sim_->world(); }
const ParticleState& Session::particles() const { return sim_->world().particles; }
std::span<const BondTable> Session::bond_tables() const { return sim_->world().bonds; }
const ContactTable& Session::contacts() const { return sim_->world().contacts; }
std::span<const BreakEvent> Session::breaks() const { return sim_->world().breaks; }
std::int64_t Session::step_count() const { return sim_->world().step; }
double Session::time() const { return sim_->world().time; }
bool Session::quasi_static() const { return sim_->quasi_static(); }
double Session::applied_strain() const { return sim_->current_strain(); }
std::int64_t Session::load_step() const { return sim_->load_step(); }

namespace {

// The particle columns by name; the rotational ones exist with rotations only.
template <class State>
auto named_columns(State& P) {
  return std::array{std::pair{"x", &P.x},           std::pair{"y", &P.y},
                    std::pair{"x0", &P.x0},         std::pair{"y0", &P.y0},
                    std::pair{"vx", &P.vx},         std::pair{"vy", &P.vy},
                    std::pair{"fx", &P.fx},         std::pair{"fy", &P.fy},
                    std::pair{"mass", &P.mass},     std::pair{"inv_mass_x", &P.inv_mass_x},
                    std::pair{"inv_mass_y", &P.inv_mass_y}, std::pair{"radius", &P.radius},
                    std::pair{"theta", &P.theta},   std::pair{"theta0", &P.theta0},
                    std::pair{"omega", &P.omega},   std::pair{"torque", &P.torque},
                    std::pair{"inertia", &P.inertia}, std::pair{"inv_inertia", &P.inv_inertia}};
}
constexpr std::size_t kTranslationalColumns = 12;

}  // namespace

std::vector<std::string> Session::particle_column_names() const {
  std::vector<std::string> out;
  const auto cols = named_columns(particles());
  const std::size_t n = particles().has_rotations ? cols.size() : kTranslationalColumns;
  for (std::size_t k = 0; k < n; ++k) out.emplace_back(cols[k].first);
  return out;
}

std::span<const double> Session::particle_column(std::string_view name) const {
  const auto cols = named_columns(particles());
  for (std::size_t k = 0; k < cols.size(); ++k) {
    if (name != cols[k].first) continue;
    if (k >= kTranslationalColumns && !particles().has_rotations)
      throw SessionError("particle column '" + std::string(name) +
                         "': this scene has no rotational degrees of freedom (no plugin needs them)");
    return *cols[k].second;
  }
  throw SessionError("no particle column '" + std::string(name) + "'; there are: " + join(particle_column_names()));
}

Observables Session::observables() const { return sim_->observe(); }

double Session::observable(const std::string& name) const {
  const Observables o = sim_->observe();
  if (const double* v = o.find(name)) return *v;
  throw SessionError("no observable '" + name + "'; this session has: " + join(o.names));
}

std::vector<std::string> Session::observable_names() const { return sim_->observe().names; }

std::vector<CheckpointSection> Session::checkpoint() const { return sim_->checkpoint(); }

void Session::write_checkpoint(const std::string& path) const { fracdem::write_checkpoint(path, sim_->checkpoint()); }

void Session::restore(const CheckpointFile& file, bool allow_changes) {
  if (sim_->prepared() || sim_->world().step != 0)
    throw SessionError("Session::restore(" + file.path +
                       "): the session has been prepared or stepped; restore into a freshly built session");
  sim_->restore(file.sections, file.path, allow_changes);
}

bool Session::restarted() const { return sim_->restarted(); }

void Session::open_outputs(const std::string& out_dir) {
  if (outputs_open_) throw SessionError("Session::open_outputs(" + out_dir + "): the outputs are open already");
  require_prepared("open_outputs()");
  sim_->open_folder(out_dir);
  if (!sim_->restarted()) sim_->reset_output_schedule();
  outputs_open_ = true;
  sim_->open_outputs();
}

void Session::write_outputs(bool force) {
  if (!outputs_open_) throw SessionError("Session::write_outputs() before open_outputs()");
  sim_->record(force, false);
}

void Session::close_outputs() {
  if (!outputs_open_) return;
  outputs_open_ = false;
  sim_->close_outputs();
  RunResult r;
  r.stop_reason = "closed by the program driving the session";
  r.steps = sim_->world().step;
  sim_->finish_folder(r);
  if (r.status == RunStatus::Failed) throw OutputError(r.stop_reason);
}

namespace {

void require_finite(std::span<const double> v, const char* what) {
  for (std::size_t p = 0; p < v.size(); ++p)
    if (!std::isfinite(v[p]))
      throw SessionError(std::string("Session::set_velocities: ") + what + "[" + std::to_string(p) + "] is " +
                         std::to_string(v[p]) + "; velocities must be finite");
}

}  // namespace

void Session::set_velocities(std::span<const double> vx, std::span<const double> vy) {
  require_prepared("set_velocities()");
  ParticleState& P = sim_->mutable_world().particles;
  if (vx.size() != P.n || vy.size() != P.n)
    throw SessionError("Session::set_velocities: expected " + std::to_string(P.n) + " values each, found " +
                       std::to_string(vx.size()) + " and " + std::to_string(vy.size()));
  require_finite(vx, "vx");
  require_finite(vy, "vy");
  std::copy(vx.begin(), vx.end(), P.vx.begin());
  std::copy(vy.begin(), vy.end(), P.vy.begin());
  sim_->state_changed();
}

std::size_t Session::move_group(std::string_view group, double dx, double dy) {
  require_prepared("move_group()");
  if (!std::isfinite(dx) || !std::isfinite(dy))
    throw SessionError("Session::move_group(" + std::string(group) + "): the displacement must be finite");
  World& w = sim_->mutable_world();
  const auto& names = w.group_names;
  const auto it = std::find(names.begin(), names.end(), group);
  if (it == names.end())
    throw SessionError("Session::move_group: no group '" + std::string(group) + "'; the model has " +
                       (names.empty() ? std::string("no named groups") : join(names)));
  const std::uint32_t bit = 1u << (it - names.begin());
  ParticleState& P = w.particles;
  std::size_t moved = 0;
  for (std::size_t p = 0; p < P.n; ++p)
    if (P.group[p] & bit) P.x[p] += dx, P.y[p] += dy, ++moved;
  sim_->state_changed();
  return moved;
}

std::string Session::describe_pipeline() const { return sim_->describe_pipeline(); }
const std::vector<std::string>& Session::warnings() const { return sim_->warnings(); }

}  // namespace fracdem
