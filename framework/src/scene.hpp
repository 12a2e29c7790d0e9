#pragma once
// A scene file, read and checked against the schema of every plugin it names.
// Loading collects all errors (Diagnostics) before anything is allocated.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "diagnostics.hpp"
#include "fracdem/schema.hpp"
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
  Block model;
  std::vector<Block> bonds, fracture, contacts, walls, loading, output, analyses;
  std::optional<Block> damping;
  Block integrator;
  Params stop, measure;
  std::optional<Params> neighbors;  // broad-phase settings (scenes with a contact law)
  std::optional<Params> gravity;    // body force m g
  std::optional<Params> checkpoint;  // every, keep (checkpoint.cpp)
  std::optional<Params> quasi_static;  // load-step driver (quasi_static.cpp)
  Location quasi_static_where;         // of that block, for build errors
  YAML::Node resolved;  // the scene with every default filled in
};

struct Override {
  std::string text;  // as given: key.path=value
  std::string path;  // canonical: bonds[0].E
};

struct SceneOptions {
  std::vector<std::string> set;      // --set key.path=value
  std::optional<std::uint64_t> seed; // --seed
};

// Reads and validates `file`. On any error, `diag` holds them all and the
// returned scene must not be used.
Scene load_scene(const std::string& file, const SceneOptions& opts, PluginCatalog& catalog, Diagnostics& diag);
// Same, from text (tests, fuzzing); `name` stands in for the file name.
Scene load_scene_text(const std::string& text, const std::string& name, const SceneOptions& opts,
                      PluginCatalog& catalog, Diagnostics& diag);

// Schemas of the kernel's own blocks (also used by `fracdem plugins --describe`).
void describe_stop(Schema& s);
void describe_measure(Schema& s);
void describe_neighbors(Schema& s);
void describe_gravity(Schema& s);
void describe_checkpoint(Schema& s);
void describe_quasi_static(Schema& s);

std::string emit_yaml(const YAML::Node& n);

}  // namespace fracdem
