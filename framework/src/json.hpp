#pragma once
// Minimal JSON writing for run.json: strings escaped, YAML trees converted.

#include <yaml-cpp/yaml.h>

#include <string>

namespace fracdem {
std::string json_string(const std::string& s);
std::string json_number(double v);
std::string yaml_to_json(const YAML::Node& n, int indent = 0);
}  // namespace fracdem
