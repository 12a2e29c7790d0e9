#pragma once
// Human-readable descriptions of plugin schemas: `fracdem plugins --describe`
// and the parameter reference in docs/ come from the same text.

#include <string>
#include <vector>

#include "plugin_catalog.hpp"

namespace fracdem {
std::string describe_plugin(const PluginInfo& p);
bool is_kernel_block(const std::string& name);  // stop, measure, quasi_static, neighbors, gravity
std::string describe_kernel_block(const std::string& name);
std::string parameter_reference_markdown(const std::vector<const PluginInfo*>& plugins);
}  // namespace fracdem
