// The resolved scene: every block with every default filled in, in a fixed
// key order, rerunnable as it stands (scene.resolved.yaml, checkpoints, run.json).

#include "scene.hpp"

#include "param_parse.hpp"

namespace fracdem {

std::string emit_yaml(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << n;
  return std::string(e.c_str()) + "\n";
}

namespace {

YAML::Node block_yaml(const Block& b, const Schema& schema) {
  YAML::Node n;
  n["type"] = b.type;
  if (!b.bond_family.empty()) n["family"] = b.bond_family;
  for (auto& s : schema.params()) {
    auto it = b.params.values().find(s.name);
    if (it != b.params.values().end()) n[s.name] = to_yaml(it->second, &s);
  }
  return n;
}

YAML::Node params_yaml(const Params& p, void (*describe)(Schema&)) {
  Schema schema;
  describe(schema);
  YAML::Node n(YAML::NodeType::Map);
  for (auto& s : schema.params()) {
    auto it = p.values().find(s.name);
    if (it != p.values().end()) n[s.name] = to_yaml(it->second, &s);
  }
  return n;
}

}  // namespace

YAML::Node resolved_scene_yaml(const Scene& scene) {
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
  if (scene.quasi_static) r["quasi_static"] = params_yaml(*scene.quasi_static, describe_quasi_static);
  if (scene.gravity) r["gravity"] = params_yaml(*scene.gravity, describe_gravity);
  if (scene.checkpoint) r["checkpoint"] = params_yaml(*scene.checkpoint, describe_checkpoint);
  if (scene.neighbors) r["neighbors"] = params_yaml(*scene.neighbors, describe_neighbors);
  r["stop"] = params_yaml(scene.stop, describe_stop);
  r["measure"] = params_yaml(scene.measure, describe_measure);
  return r;
}

}  // namespace fracdem
