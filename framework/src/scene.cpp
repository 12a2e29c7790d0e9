#include "scene.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "param_parse.hpp"

namespace fs = std::filesystem;

namespace fracdem {

namespace {

// The kernel's own top-level keys, before and after the plugin families' (fracdem/families.hpp).
const char* const kKernelKeysBefore[] = {"fracdem", "seed", "plugin_path"};
const char* const kKernelKeysAfter[] = {"gravity", "quasi_static", "neighbors", "stop", "measure", "checkpoint"};

const std::vector<std::string>& top_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k(std::begin(kKernelKeysBefore), std::end(kKernelKeysBefore));
    for (const FamilyInfo& f : families()) k.push_back(f.scene_key);
    k.insert(k.end(), std::begin(kKernelKeysAfter), std::end(kKernelKeysAfter));
    return k;
  }();
  return keys;
}

// "a bond", "an integrator": for messages.
std::string article(const std::string& word) {
  return (std::string("aeiou").find(word.empty() ? 'x' : word[0]) != std::string::npos ? "an " : "a ") + word;
}

class Loader {
 public:
  Loader(std::string file, PluginCatalog& cat, Diagnostics& diag, std::vector<Override> ov)
      : file_(std::move(file)), catalog_(cat), diag_(diag), overrides_(std::move(ov)) {}

  Location loc(const YAML::Node& n, const std::string& path) const {
    // The last matching override is the one whose value is there now.
    for (auto o = overrides_.rbegin(); o != overrides_.rend(); ++o)
      if (path == o->path || path.rfind(o->path + ".", 0) == 0 || path.rfind(o->path + "[", 0) == 0)
        return Location{"--set " + o->text, 0, 0};
    Location l{file_, 0, 0};
    const YAML::Mark m = n.Mark();
    if (m.line >= 0) l.line = m.line + 1, l.column = m.column + 1;
    return l;
  }
  void error(const YAML::Node& n, const std::string& path, const std::string& msg) {
    diag_.error(loc(n, path), path, msg);
  }
  Report reporter() {
    return [this](const YAML::Node& at, const std::string& path, const std::string& msg) { error(at, path, msg); };
  }

  bool check_duplicates(const YAML::Node& map, const std::string& path) {
    std::set<std::string> keys;
    bool dup = false;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!keys.insert(k).second) {
        error(it->first, path.empty() ? k : path + "." + k, "duplicate key '" + k + "' (each key may appear once)");
        dup = true;
      }
    }
    return dup;
  }

  // Validates a map against a schema; `reserved` keys are the kernel's and skipped.
  Params params(const YAML::Node& map, const Schema& schema, const std::string& path, const std::string& owner,
                const std::vector<std::string>& reserved) {
    return parse_map(map, schema, path, owner, reserved, reporter());
  }

  // A plugin block: a map whose `type` names the plugin.
  std::optional<Block> block(const YAML::Node& n, const std::string& fam, const std::string& path,
                             const std::vector<std::string>& reserved = {}) {
    if (!n.IsMap()) {
      error(n, path, "expected a map with a 'type' key naming " + article(fam) + " plugin, found " + describe_node(n));
      return std::nullopt;
    }
    YAML::Node type_node(YAML::NodeType::Undefined);
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.Scalar() == "type") type_node = it->second;
    if (!type_node.IsDefined()) {
      auto names = catalog_.available(fam);
      error(n, path, "missing 'type': expected the name of " + article(fam) + " plugin (" +
                         (names.empty() ? std::string("none available") : join(names)) + ")");
      return std::nullopt;
    }
    if (!type_node.IsScalar()) {
      error(type_node, path + ".type", "expected the name of " + article(fam) + " plugin, found " + describe_node(type_node));
      return std::nullopt;
    }
    Block b;
    b.family = fam;
    b.type = type_node.Scalar();
    b.path = path;
    b.where = loc(n, path);
    try {
      b.plugin = &catalog_.get(fam, b.type);
    } catch (const PluginError& e) {
      error(type_node, path + ".type", e.what());
      check_duplicates(n, path);
      return std::nullopt;
    }
    std::vector<std::string> res = reserved;
    res.push_back("type");
    b.params = params(n, b.plugin->schema, path, fam + " plugin '" + b.type + "'", res);
    return b;
  }

  std::vector<Block> block_list(const YAML::Node& n, const std::string& fam, const std::string& key,
                                const std::vector<std::string>& reserved = {}) {
    std::vector<Block> out;
    if (!n.IsDefined() || n.IsNull()) return out;
    if (n.IsMap()) {  // a single block is accepted where a list is expected
      if (auto b = block(n, fam, key + "[0]", reserved)) out.push_back(*b);
      return out;
    }
    if (!n.IsSequence()) {
      error(n, key, "expected a list of " + fam + " blocks, found " + describe_node(n));
      return out;
    }
    for (std::size_t k = 0; k < n.size(); ++k)
      if (auto b = block(n[k], fam, key + "[" + std::to_string(k) + "]", reserved)) out.push_back(*b);
    return out;
  }

  std::string file_;
  PluginCatalog& catalog_;
  Diagnostics& diag_;
  std::vector<Override> overrides_;
};

// Folders relative to the scene file become absolute, so the resolved scene
// written next to the output reruns from anywhere.
void set_path(Scene& scene, const std::string& base_dir) {
  for (auto& p : scene.plugin_path) {
    fs::path q(p);
    if (q.is_relative()) q = fs::path(base_dir) / q;
    p = fs::absolute(q).lexically_normal().string();
  }
}

}  // namespace

std::string emit_yaml(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << n;
  return std::string(e.c_str()) + "\n";
}

static YAML::Node block_yaml(const Block& b, const Schema& schema) {
  YAML::Node n;
  n["type"] = b.type;
  if (!b.bond_family.empty()) n["family"] = b.bond_family;
  for (auto& s : schema.params()) {
    auto it = b.params.values().find(s.name);
    if (it != b.params.values().end()) n[s.name] = to_yaml(it->second, &s);
  }
  return n;
}

static YAML::Node params_yaml(const Params& p, const Schema& schema) {
  YAML::Node n(YAML::NodeType::Map);
  for (auto& s : schema.params()) {
    auto it = p.values().find(s.name);
    if (it != p.values().end()) n[s.name] = to_yaml(it->second, &s);
  }
  return n;
}

Scene load_scene_text(const std::string& text, const std::string& name, const SceneOptions& opts,
                      PluginCatalog& catalog, Diagnostics& diag) {
  Scene scene;
  scene.file = name;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    diag.error(Location{name, e.mark.line + 1, e.mark.column + 1}, "", "malformed YAML: " + e.msg);
    return scene;
  } catch (const YAML::Exception& e) {
    diag.error(Location{name, 0, 0}, "", "malformed YAML: " + e.msg);
    return scene;
  }
  return load_scene_yaml(root, name, opts, catalog, diag);
}

Scene load_scene_yaml(YAML::Node root, const std::string& name, const SceneOptions& opts, PluginCatalog& catalog,
                      Diagnostics& diag) {
  Scene scene;
  scene.file = name;
  // A scene file's errors without a place of their own point at its top; a
  // scene built in code has no lines: its errors carry the key path alone.
  const Location top{name, root.Mark().line >= 0 ? 1 : 0, root.Mark().line >= 0 ? 1 : 0};
  if (!root.IsMap()) {
    diag.error(top, "", "expected a map of scene blocks (fracdem, model, bonds, integrator, ...), found " +
                                             describe_node(root));
    return scene;
  }
  std::vector<Override> overrides;
  for (auto& s : opts.set) {
    Override o;
    const std::string err = apply_override(root, s, o);
    if (!err.empty()) diag.error(Location{"--set " + s, 0, 0}, "", err);
    else overrides.push_back(o);
  }
  Loader L(name, catalog, diag, overrides);
  L.check_duplicates(root, "");

  // Unknown top-level keys.
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(top_keys().begin(), top_keys().end(), k) == top_keys().end()) {
      std::string msg = "unknown top-level key '" + k + "'";
      const std::string near = nearest_name(k, top_keys());
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      L.error(it->first, k, msg + "; valid keys: " + join(top_keys()));
    }
  }
  auto get = [&](const std::string& k) {
    YAML::Node found(YAML::NodeType::Undefined);
    for (auto it = root.begin(); it != root.end(); ++it)
      if (it->first.Scalar() == k) { found = it->second; break; }
    return found;
  };

  // Format version.
  {
    YAML::Node v = get("fracdem");
    ParamSpec s;
    s.name = "fracdem";
    s.type = ParamType::Integer;
    s.min = 1;
    s.max = 1;
    if (!v.IsDefined())
      diag.error(top, "fracdem", "missing the scene format version: add 'fracdem: 1' at the top");
    else if (auto val = parse_param(s, v, "fracdem", L.reporter()))
      scene.format_version = static_cast<int>(std::get<std::int64_t>(*val));
  }
  // Seed.
  if (YAML::Node v = get("seed"); v.IsDefined()) {
    ParamSpec s;
    s.type = ParamType::Integer;
    s.min = 0;
    if (auto val = parse_param(s, v, "seed", L.reporter())) scene.seed = static_cast<std::uint64_t>(std::get<std::int64_t>(*val));
  }
  if (opts.seed) scene.seed = *opts.seed;
  // Plugin path, before any plugin is looked up.
  if (YAML::Node v = get("plugin_path"); v.IsDefined()) {
    if (v.IsScalar()) scene.plugin_path.push_back(v.Scalar());
    else if (v.IsSequence()) {
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (v[k].IsScalar()) scene.plugin_path.push_back(v[k].Scalar());
        else L.error(v[k], "plugin_path[" + std::to_string(k) + "]", "expected a folder name, found " + describe_node(v[k]));
      }
    } else {
      L.error(v, "plugin_path", "expected a folder or a list of folders, found " + describe_node(v));
    }
    set_path(scene, fs::path(name).parent_path().string());
    for (std::size_t k = 0; k < scene.plugin_path.size(); ++k) {
      std::error_code ec;
      if (!fs::is_directory(scene.plugin_path[k], ec))
        L.error(v.IsSequence() ? v[k] : v, v.IsSequence() ? "plugin_path[" + std::to_string(k) + "]" : "plugin_path",
                "expected a folder of plugin libraries, found no folder " + scene.plugin_path[k]);
      catalog.append_dir(scene.plugin_path[k]);
    }
  }

  // Plugin blocks, family by family (fracdem/families.hpp).
  for (const FamilyInfo& f : families()) {
    YAML::Node v = get(f.scene_key);
    auto& into = scene.of(f.id);
    switch (f.count) {
      case Multiplicity::exactly_one:
        if (!v.IsDefined()) diag.error(top, f.scene_key, f.missing_hint);
        else if (auto b = L.block(v, f.name, f.scene_key)) into.push_back(*b);
        break;
      case Multiplicity::at_most_one:
        if (v.IsDefined() && !v.IsNull())
          if (auto b = L.block(v, f.name, f.scene_key)) into.push_back(*b);
        break;
      case Multiplicity::list:
        // A bond block may name the generated family it takes.
        into = L.block_list(v, f.name, f.scene_key,
                            f.id == FamilyId::bond ? std::vector<std::string>{"family"} : std::vector<std::string>{});
        break;
    }
  }

  // Bond family selectors.
  {
    YAML::Node bonds = get("bonds");
    for (auto& b : scene.of(FamilyId::bond)) {
      const std::size_t idx = std::stoul(b.path.substr(6, b.path.size() - 7));
      YAML::Node bn = bonds.IsSequence() ? bonds[idx] : bonds;
      for (auto it = bn.begin(); it != bn.end(); ++it)
        if (it->first.Scalar() == "family") {
          if (it->second.IsScalar()) b.bond_family = it->second.Scalar();
          else L.error(it->second, b.path + ".family", "expected the name of a bond family, found " + describe_node(it->second));
        }
    }
  }

  // Kernel blocks.
  Schema stop_schema, measure_schema;
  describe_stop(stop_schema);
  describe_measure(measure_schema);
  if (YAML::Node v = get("stop"); !v.IsDefined()) {
    diag.error(top, "stop", "missing 'stop': expected a map with max_steps or max_time (and optionally broken_in_two)");
  } else if (!v.IsMap()) {
    L.error(v, "stop", "expected a map with max_steps or max_time, found " + describe_node(v));
  } else {
    scene.stop = L.params(v, stop_schema, "stop", "the stop block", {});
    if (!scene.stop.has("max_steps") && !scene.stop.has("max_time") && !get("quasi_static").IsDefined())
      L.error(v, "stop", "expected max_steps or max_time (or both), found neither: a run needs an end (a quasi_static "
                         "run ends at its max_strain: give stop: {} there)");
  }
  if (YAML::Node v = get("quasi_static"); v.IsDefined()) {
    Schema qs;
    describe_quasi_static(qs);
    if (!v.IsMap()) L.error(v, "quasi_static", "expected a map such as {strain_step: 1e-5, max_strain: 0.01}, found " + describe_node(v));
    else scene.quasi_static = L.params(v, qs, "quasi_static", "the quasi_static block", {});
    scene.quasi_static_where = L.loc(v, "quasi_static");
  }
  struct Optional {
    const char* key;
    void (*describe)(Schema&);
    const char* example;
    std::optional<Params>* into;
  };
  for (const Optional& o : {Optional{"neighbors", describe_neighbors, "{skin: 0.05}", &scene.neighbors},
                            Optional{"gravity", describe_gravity, "{g: [0, -9.81]}", &scene.gravity},
                            Optional{"checkpoint", describe_checkpoint, "{every: 10000, keep: 2}", &scene.checkpoint}}) {
    YAML::Node v = get(o.key);
    if (!v.IsDefined()) continue;
    Schema schema;
    o.describe(schema);
    if (!v.IsMap()) {
      L.error(v, o.key, std::string("expected a map such as ") + o.example + ", found " + describe_node(v));
      continue;
    }
    *o.into = L.params(v, schema, o.key, std::string("the ") + o.key + " block", {});
  }
  if (YAML::Node v = get("measure"); v.IsDefined()) {
    if (!v.IsMap()) L.error(v, "measure", "expected a map such as {axis: x}, found " + describe_node(v));
    else scene.measure = L.params(v, measure_schema, "measure", "the measure block", {});
  } else {
    scene.measure.set("axis", std::string("x"));
  }

  if (!diag.empty()) return scene;

  // The resolved scene, every default filled in, rerunnable as it stands.
  YAML::Node r;
  r["fracdem"] = scene.format_version;
  r["seed"] = scene.seed;
  if (!scene.plugin_path.empty()) r["plugin_path"] = scene.plugin_path;
  for (const FamilyInfo& f : families()) {
    const auto& blocks = scene.of(f.id);
    if (f.count != Multiplicity::list) {
      if (!blocks.empty()) r[f.scene_key] = block_yaml(blocks.front(), blocks.front().plugin->schema);
      continue;
    }
    if (blocks.empty() && !f.listed_when_empty) continue;
    YAML::Node l(YAML::NodeType::Sequence);
    for (auto& b : blocks) l.push_back(block_yaml(b, b.plugin->schema));
    r[f.scene_key] = l;
  }
  if (scene.quasi_static) {
    Schema qs;
    describe_quasi_static(qs);
    r["quasi_static"] = params_yaml(*scene.quasi_static, qs);
  }
  if (scene.gravity) {
    Schema g;
    describe_gravity(g);
    r["gravity"] = params_yaml(*scene.gravity, g);
  }
  if (scene.checkpoint) {
    Schema c;
    describe_checkpoint(c);
    r["checkpoint"] = params_yaml(*scene.checkpoint, c);
  }
  if (scene.neighbors) {
    Schema nb;
    describe_neighbors(nb);
    r["neighbors"] = params_yaml(*scene.neighbors, nb);
  }
  r["stop"] = params_yaml(scene.stop, stop_schema);
  r["measure"] = params_yaml(scene.measure, measure_schema);
  scene.resolved = r;
  return scene;
}

Scene load_scene(const std::string& file, const SceneOptions& opts, PluginCatalog& catalog, Diagnostics& diag) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    diag.error(Location{file, 0, 0}, "", "cannot open the scene file: " + std::string(std::strerror(errno)));
    return Scene{};
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_scene_text(ss.str(), file, opts, catalog, diag);
}

}  // namespace fracdem
