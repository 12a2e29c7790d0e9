#include "scene.hpp"

#include <algorithm>
#include <charconv>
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

// Where a scene's errors without a place of their own point: a scene file's
// top; a scene built in code has no lines, so its errors carry the key path alone.
Location top_of(const YAML::Node& root, const std::string& name) {
  const int at = root.Mark().line >= 0 ? 1 : 0;
  return Location{name, at, at};
}

// Reads one scene tree into a Scene, part by part, collecting every error.
class SceneReader {
 public:
  SceneReader(const YAML::Node& root, const std::string& name, Loader& L, Diagnostics& diag, Scene& scene)
      : root_(root), name_(name), L_(L), diag_(diag), scene_(scene),
        top_(top_of(root, name)) {}

  void read(const SceneOptions& opts, PluginCatalog& catalog) {
    check_top_keys();
    read_version_and_seed(opts);
    read_plugin_path(catalog);  // before any plugin is looked up
    read_plugin_blocks();
    read_bond_families();
    read_stop_and_quasi_static();
    read_optional_blocks();
    read_measure();
  }

 private:
  YAML::Node get(const std::string& k) const {
    for (auto it = root_.begin(); it != root_.end(); ++it)
      if (it->first.Scalar() == k) return it->second;
    return YAML::Node(YAML::NodeType::Undefined);
  }

  void check_top_keys() {
    L_.check_duplicates(root_, "");
    for (auto it = root_.begin(); it != root_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(top_keys().begin(), top_keys().end(), k) != top_keys().end()) continue;
      std::string msg = "unknown top-level key '" + k + "'";
      const std::string near = nearest_name(k, top_keys());
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      L_.error(it->first, k, msg + "; valid keys: " + join(top_keys()));
    }
  }

  void read_version_and_seed(const SceneOptions& opts) {
    ParamSpec version;
    version.name = "fracdem";
    version.type = ParamType::Integer;
    version.min = 1;
    version.max = 1;
    if (YAML::Node v = get("fracdem"); !v.IsDefined())
      diag_.error(top_, "fracdem", "missing the scene format version: add 'fracdem: 1' at the top");
    else if (auto val = parse_param(version, v, "fracdem", L_.reporter()))
      scene_.format_version = static_cast<int>(std::get<std::int64_t>(*val));
    if (YAML::Node v = get("seed"); v.IsDefined()) {
      // Seeds are full 64-bit unsigned integers: written digit by digit, they
      // never pass through a double (whose whole numbers end at 2^53).
      std::uint64_t seed = 0;
      const std::string text = v.IsScalar() ? v.Scalar() : std::string();
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
      if (!text.empty() && ec == std::errc() && end == text.data() + text.size()) {
        scene_.seed = seed;
      } else {
        ParamSpec spec;  // 5.0 or 1e6 still read as whole numbers; the rest gets the usual message
        spec.type = ParamType::Integer;
        spec.min = 0;
        if (ec == std::errc::result_out_of_range)
          L_.error(v, "seed", "expected a whole number from 0 to 18446744073709551615 (2^64 - 1), found " + text);
        else if (auto val = parse_param(spec, v, "seed", L_.reporter()))
          scene_.seed = static_cast<std::uint64_t>(std::get<std::int64_t>(*val));
      }
    }
    if (opts.seed) scene_.seed = *opts.seed;
  }

  void read_plugin_path(PluginCatalog& catalog) {
    YAML::Node v = get("plugin_path");
    if (!v.IsDefined()) return;
    if (v.IsScalar()) {
      scene_.plugin_path.push_back(v.Scalar());
    } else if (v.IsSequence()) {
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (v[k].IsScalar()) scene_.plugin_path.push_back(v[k].Scalar());
        else L_.error(v[k], "plugin_path[" + std::to_string(k) + "]", "expected a folder name, found " + describe_node(v[k]));
      }
    } else {
      L_.error(v, "plugin_path", "expected a folder or a list of folders, found " + describe_node(v));
    }
    set_path(scene_, fs::path(name_).parent_path().string());
    for (std::size_t k = 0; k < scene_.plugin_path.size(); ++k) {
      std::error_code ec;
      if (!fs::is_directory(scene_.plugin_path[k], ec))
        L_.error(v.IsSequence() ? v[k] : v, v.IsSequence() ? "plugin_path[" + std::to_string(k) + "]" : "plugin_path",
                 "expected a folder of plugin libraries, found no folder " + scene_.plugin_path[k]);
      catalog.append_dir(scene_.plugin_path[k]);
    }
  }

  // Plugin blocks, family by family (fracdem/families.hpp).
  void read_plugin_blocks() {
    for (const FamilyInfo& f : families()) {
      YAML::Node v = get(f.scene_key);
      auto& into = scene_.of(f.id);
      switch (f.count) {
        case Multiplicity::exactly_one:
          if (!v.IsDefined()) diag_.error(top_, f.scene_key, f.missing_hint);
          else if (auto b = L_.block(v, f.name, f.scene_key)) into.push_back(*b);
          break;
        case Multiplicity::at_most_one:
          if (v.IsDefined() && !v.IsNull())
            if (auto b = L_.block(v, f.name, f.scene_key)) into.push_back(*b);
          break;
        case Multiplicity::list:
          // A bond block may name the generated family it takes.
          into = L_.block_list(v, f.name, f.scene_key,
                               f.id == FamilyId::bond ? std::vector<std::string>{"family"} : std::vector<std::string>{});
          break;
      }
    }
  }

  // The generated bond family each bond block takes (its `family` key).
  void read_bond_families() {
    YAML::Node bonds = get("bonds");
    for (auto& b : scene_.of(FamilyId::bond)) {
      const std::size_t idx = std::stoul(b.path.substr(6, b.path.size() - 7));
      YAML::Node bn = bonds.IsSequence() ? bonds[idx] : bonds;
      for (auto it = bn.begin(); it != bn.end(); ++it) {
        if (it->first.Scalar() != "family") continue;
        if (it->second.IsScalar()) b.bond_family = it->second.Scalar();
        else L_.error(it->second, b.path + ".family", "expected the name of a bond family, found " + describe_node(it->second));
      }
    }
  }

  void read_stop_and_quasi_static() {
    Schema stop_schema;
    describe_stop(stop_schema);
    if (YAML::Node v = get("stop"); !v.IsDefined()) {
      diag_.error(top_, "stop", "missing 'stop': expected a map with max_steps or max_time (and optionally broken_in_two)");
    } else if (!v.IsMap()) {
      L_.error(v, "stop", "expected a map with max_steps or max_time, found " + describe_node(v));
    } else {
      scene_.stop = L_.params(v, stop_schema, "stop", "the stop block", {});
      if (!scene_.stop.has("max_steps") && !scene_.stop.has("max_time") && !get("quasi_static").IsDefined())
        L_.error(v, "stop", "expected max_steps or max_time (or both), found neither: a run needs an end (a quasi_static "
                            "run ends at its max_strain: give stop: {} there)");
    }
    if (YAML::Node v = get("quasi_static"); v.IsDefined()) {
      Schema qs;
      describe_quasi_static(qs);
      if (!v.IsMap()) L_.error(v, "quasi_static", "expected a map such as {strain_step: 1e-5, max_strain: 0.01}, found " + describe_node(v));
      else scene_.quasi_static = L_.params(v, qs, "quasi_static", "the quasi_static block", {});
      scene_.quasi_static_where = L_.loc(v, "quasi_static");
    }
  }

  void read_optional_blocks() {
    struct Optional {
      const char* key;
      void (*describe)(Schema&);
      const char* example;
      std::optional<Params>* into;
    };
    for (const Optional& o : {Optional{"neighbors", describe_neighbors, "{skin: 0.05}", &scene_.neighbors},
                              Optional{"gravity", describe_gravity, "{g: [0, -9.81]}", &scene_.gravity},
                              Optional{"checkpoint", describe_checkpoint, "{every: 10000, keep: 2}", &scene_.checkpoint}}) {
      YAML::Node v = get(o.key);
      if (!v.IsDefined()) continue;
      Schema schema;
      o.describe(schema);
      if (!v.IsMap()) {
        L_.error(v, o.key, std::string("expected a map such as ") + o.example + ", found " + describe_node(v));
        continue;
      }
      *o.into = L_.params(v, schema, o.key, std::string("the ") + o.key + " block", {});
    }
  }

  void read_measure() {
    Schema measure_schema;
    describe_measure(measure_schema);
    if (YAML::Node v = get("measure"); v.IsDefined()) {
      if (!v.IsMap()) L_.error(v, "measure", "expected a map such as {axis: x}, found " + describe_node(v));
      else scene_.measure = L_.params(v, measure_schema, "measure", "the measure block", {});
    } else {
      scene_.measure.set("axis", std::string("x"));
    }
  }

  const YAML::Node& root_;
  const std::string& name_;
  Loader& L_;
  Diagnostics& diag_;
  Scene& scene_;
  const Location top_;
};

// Scene files are written by hand or by scripts: a few kB. Models are made by
// generator plugins, never listed, so a file of many MiB is a mistake, and
// parsing one costs a minute and gigabytes before any error could be said.
constexpr std::size_t kMaxSceneBytes = 4u << 20;
// Flow collections ([ and {) nested deeper than this are a mistake too; the
// parser recurses on them.
constexpr int kMaxNesting = 64;

std::string scene_too_large(std::size_t bytes) {
  return "the scene is " + std::to_string(bytes) + " bytes; scene files are limited to " +
         std::to_string(kMaxSceneBytes) + " bytes (4 MiB): a model is made by its generator's parameters, not listed";
}

// Checks what the YAML parser handles badly before it runs: size and nesting.
bool scene_text_is_sane(const std::string& text, const std::string& name, Diagnostics& diag) {
  if (text.size() > kMaxSceneBytes) {
    diag.error(Location{name, 0, 0}, "", scene_too_large(text.size()));
    return false;
  }
  int depth = 0, line = 1, column = 0;
  char quote = 0;
  bool comment = false;
  for (const char c : text) {
    ++column;
    if (c == '\n') {
      ++line, column = 0, comment = false;
      if (quote == '\'') quote = 0;  // a plain scalar's apostrophe ("don't") is not a quote
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '#') comment = true;
    else if (c == '"' || c == '\'') quote = c;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) {
        diag.error(Location{name, line, column}, "",
                   "nesting deeper than " + std::to_string(kMaxNesting) + " levels of [ ] or { }: a scene is a few "
                   "levels deep; look for brackets that are not closed");
        return false;
      }
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
  return true;
}

// "; line 3 is indented with a tab ..." when the line of a parse error, or the
// line before it, starts with a tab: YAML allows only spaces there.
std::string tab_hint(const std::string& text, int error_line) {
  int line = 1;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (line == error_line - 1 || line == error_line) {
      const std::size_t first = text.find_first_not_of(' ', at);
      if (first < end && text[first] == '\t')
        return "; line " + std::to_string(line) + " is indented with a tab: YAML indents with spaces only";
    }
    if (line >= error_line) break;
    at = end + 1;
    ++line;
  }
  return "";
}

}  // namespace

Scene load_scene_text(const std::string& text, const std::string& name, const SceneOptions& opts,
                      PluginCatalog& catalog, Diagnostics& diag) {
  Scene scene;
  scene.file = name;
  if (!scene_text_is_sane(text, name, diag)) return scene;
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    diag.error(Location{name, e.mark.line + 1, e.mark.column + 1}, "",
               "malformed YAML: " + e.msg + tab_hint(text, e.mark.line + 1));
    return scene;
  } catch (const YAML::Exception& e) {
    diag.error(Location{name, 0, 0}, "", "malformed YAML: " + e.msg);
    return scene;
  }
  if (documents.size() > 1) {
    const YAML::Mark m = documents[1].Mark();
    diag.error(Location{name, m.line + 1, m.column + 1}, "",
               "a second YAML document (after '---'): a scene file holds one scene; remove the '---' line and "
               "what follows, or put the second scene in a file of its own");
    return scene;
  }
  return load_scene_yaml(documents.empty() ? YAML::Node() : documents[0], name, opts, catalog, diag);
}

Scene load_scene_yaml(YAML::Node root, const std::string& name, const SceneOptions& opts, PluginCatalog& catalog,
                      Diagnostics& diag) {
  Scene scene;
  scene.file = name;
  if (!root.IsMap()) {
    diag.error(top_of(root, name), "", "expected a map of scene blocks (fracdem, model, bonds, integrator, ...), found " +
                            describe_node(root));
    return scene;
  }
  // --set applies to the tree before anything is read from it.
  std::vector<Override> overrides;
  for (auto& s : opts.set) {
    Override o;
    const std::string err = apply_override(root, s, o);
    if (!err.empty()) diag.error(Location{"--set " + s, 0, 0}, "", err);
    else overrides.push_back(o);
  }
  Loader L(name, catalog, diag, overrides);
  SceneReader(root, name, L, diag, scene).read(opts, catalog);
  if (diag.empty()) scene.resolved = resolved_scene_yaml(scene);
  return scene;
}

Scene load_scene(const std::string& file, const SceneOptions& opts, PluginCatalog& catalog, Diagnostics& diag) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    diag.error(Location{file, 0, 0}, "", "is a directory, not a scene file: give the .yaml file of the scene");
    return Scene{};
  }
  if (const auto size = fs::file_size(file, ec); !ec && size > kMaxSceneBytes) {
    diag.error(Location{file, 0, 0}, "", scene_too_large(size));
    return Scene{};
  }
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
