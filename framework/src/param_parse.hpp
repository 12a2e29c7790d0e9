#pragma once
// Checks one YAML value against one ParamSpec.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>

#include "fracdem/schema.hpp"

namespace fracdem {

// Short description of what a node holds, for "found ..." in messages.
std::string describe_node(const YAML::Node& n);

// Reports a problem at (node, key path).
using Report = std::function<void(const YAML::Node& at, const std::string& path, const std::string& msg)>;

// Returns the value, or nothing after reporting why it is not acceptable.
std::optional<ParamValue> parse_param(const ParamSpec& spec, const YAML::Node& n, const std::string& path,
                                      const Report& report);

// Text for "expected ..." including unit and bounds, e.g. "a number > 0 (Pa)".
std::string expected_text(const ParamSpec& spec);
YAML::Node to_yaml(const ParamValue& v);
std::string value_text(const ParamValue& v);

}  // namespace fracdem
