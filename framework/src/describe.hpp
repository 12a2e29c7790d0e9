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

// Pieces the reference pages (reference_pages.hpp) share with the above.
std::string md_escape(std::string s);                                   // '|' escaped for a table cell
std::string md_table(const Schema& schema, const std::string& prefix = "");  // key | type | unit | default | description
std::string default_text(const ParamSpec& s);                           // "required", "optional" or the default
const std::vector<std::pair<const char*, void (*)(Schema&)>>& kernel_blocks();  // stop, measure, ...
}  // namespace fracdem
