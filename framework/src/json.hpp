#pragma once
// run.json's pieces on nlohmann-json: the resolved scene (a YAML tree) as JSON.

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

namespace fracdem {
// Keys in scene order; scalars as booleans, whole numbers, finite numbers or strings.
nlohmann::ordered_json yaml_to_json(const YAML::Node& n);
}  // namespace fracdem
