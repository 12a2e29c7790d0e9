#pragma once
// A scene file, read and checked against the schema of every plugin it names.
// Loading collects all errors (Diagnostics) before anything is allocated.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "diagnostics.hpp"
#include "fracdem/families.hpp"
#include "fracdem/schema.hpp"
#include "fracdem/scene_value.hpp"
#include "fracdem/session.hpp"
#include "plugin_catalog.hpp"

namespace fracdem {

struct Block {
  std::string family;  // plugin family, e.g. "bond"
  std::string type;    // plugin name, e.g. "central_spring"
  std::string path;    // where in the scene, e.g. "bonds[0]"
  Location where;      // file, line and column of the block
  const PluginInfo* plugin = nullptr;
  Params params;
  std::string bond_family;  // bonds only: generated family the law takes ("" = all)
};

struct Scene {
  std::string file;
  int format_version = 1;
  std::uint64_t seed = 1;
  std::vector<std::string> plugin_path;  // resolved against the scene's folder
  // The plugin blocks of each family (fracdem/families.hpp), in scene order;
  // an exactly_one family has one block, an at_most_one family one or none.
  std::array<std::vector<Block>, kFamilyCount> blocks;
  Params stop, measure;
  std::optional<Params> neighbors;  // broad-phase settings (scenes with a contact law)
  std::optional<Params> gravity;    // body force m g
  std::optional<Params> checkpoint;  // every, keep (checkpoint.cpp)
  std::optional<Params> quasi_static;  // load-step driver (quasi_static.cpp)
  Location quasi_static_where;         // of that block, for build errors
  YAML::Node resolved;  // the scene with every default filled in

  const std::vector<Block>& of(FamilyId f) const { return blocks[static_cast<std::size_t>(f)]; }
  std::vector<Block>& of(FamilyId f) { return blocks[static_cast<std::size_t>(f)]; }
  // Named views of the table's families, for the kernel parts that treat one.
  const Block& model() const { return of(FamilyId::generator).front(); }
  const Block& integrator() const { return of(FamilyId::integrator).front(); }
  const Block* damping() const { return of(FamilyId::damping).empty() ? nullptr : &of(FamilyId::damping).front(); }
  const std::vector<Block>& bonds() const { return of(FamilyId::bond); }
  const std::vector<Block>& fracture() const { return of(FamilyId::fracture); }
  const std::vector<Block>& contacts() const { return of(FamilyId::contact); }
  const std::vector<Block>& walls() const { return of(FamilyId::wall); }
  const std::vector<Block>& loading() const { return of(FamilyId::loading); }
  const std::vector<Block>& output() const { return of(FamilyId::output); }
  const std::vector<Block>& analyses() const { return of(FamilyId::analysis); }
};

struct Override {
  std::string text;  // as given: key.path=value
  std::string path;  // canonical: bonds[0].E
};

// --set key.path=value and --seed (the public API's LoadOptions).
using SceneOptions = LoadOptions;

// Reads and validates `file`. On any error, `diag` holds them all and the
// returned scene must not be used.
Scene load_scene(const std::string& file, const SceneOptions& opts, PluginCatalog& catalog, Diagnostics& diag);
// Same, from text (tests, fuzzing); `name` stands in for the file name.
Scene load_scene_text(const std::string& text, const std::string& name, const SceneOptions& opts,
                      PluginCatalog& catalog, Diagnostics& diag);

// Same, from a YAML tree (a scene built in code: its nodes have no lines, so
// errors are located by key path).
Scene load_scene_yaml(YAML::Node root, const std::string& name, const SceneOptions& opts, PluginCatalog& catalog,
                      Diagnostics& diag);
// A scene built in code as the tree the loader reads.
YAML::Node scene_value_to_yaml(const SceneValue& v);

// Schemas of the kernel's own blocks (also used by `fracdem plugins --describe`).
void describe_stop(Schema& s);
void describe_measure(Schema& s);
void describe_neighbors(Schema& s);
void describe_gravity(Schema& s);
void describe_checkpoint(Schema& s);
void describe_quasi_static(Schema& s);

std::string emit_yaml(const YAML::Node& n);
// The loaded scene with every default filled in (Scene::resolved; scene_resolved.cpp).
YAML::Node resolved_scene_yaml(const Scene& scene);

// Applies one --set key.path=value to the scene tree; "" or the message why not.
// `out` gets the text and the canonical path it reached (scene_overrides.cpp).
std::string apply_override(YAML::Node& root, const std::string& text, Override& out);

}  // namespace fracdem
