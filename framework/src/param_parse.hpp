#pragma once
// Checks one YAML value against one ParamSpec.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fracdem/schema.hpp"

namespace fracdem {

// Short description of what a node holds, for "found ..." in messages.
std::string describe_node(const YAML::Node& n);

// Reports a problem at (node, key path).
using Report = std::function<void(const YAML::Node& at, const std::string& path, const std::string& msg)>;

// Returns the value, or nothing after reporting why it is not acceptable.
std::optional<ParamValue> parse_param(const ParamSpec& spec, const YAML::Node& n, const std::string& path,
                                      const Report& report);

// Validates a map against a schema: duplicate and unknown keys (with the nearest
// valid name), every value, required parameters, fallbacks, exactly_one_of and
// together. `owner` names the map in messages ("bond plugin 'central_spring'", "a
// 'materials' entry"); `reserved` keys belong to the caller and are skipped. The
// returned Params is complete only when nothing was reported.
Params parse_map(const YAML::Node& map, const Schema& schema, const std::string& path, const std::string& owner,
                 const std::vector<std::string>& reserved, const Report& report);

// Text for "expected ..." including unit and bounds, e.g. "a number > 0 (Pa)".
std::string expected_text(const ParamSpec& spec);
// A value as YAML; with its spec, the entries of a list keep the order of the
// entry schema (otherwise alphabetical).
YAML::Node to_yaml(const ParamValue& v, const ParamSpec* spec = nullptr);
std::string value_text(const ParamValue& v);

}  // namespace fracdem
