#pragma once
// Minimal JSON writing for run.json: strings escaped, YAML trees converted.

#include <yaml-cpp/yaml.h>

#include <string>

#include "fracdem/json_text.hpp"

namespace fracdem {
std::string yaml_to_json(const YAML::Node& n, int indent = 0);
}  // namespace fracdem
