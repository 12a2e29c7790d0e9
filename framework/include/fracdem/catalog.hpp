#pragma once
// The plugins a build can load, for `fracdem plugins` and for programs that
// list or document them: what is on the search path, each plugin's schema as
// text, and the parameter reference (docs/parameters.md, docs/reference/).

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fracdem::catalog {

struct PluginSummary {
  std::string family, name, version, summary;
  std::string library;  // the file it came from, or "(built-in)"
};

struct Listing {
  std::vector<std::string> dirs;       // the search path, in order
  std::vector<PluginSummary> plugins;  // in the family table's order, then by name
  std::vector<std::string> errors;     // libraries that failed to load, each with why
};

// Loads every plugin on the search path (the build's or installation's plugin
// folder, then FRACDEM_PLUGIN_PATH); failures are listed, not thrown.
Listing list_plugins();

// The text of `fracdem plugins --describe NAME`: NAME is a plugin (`name` or
// `family/name`) or a kernel block (stop, measure, ...); nullopt when none is.
// `errors` gets the libraries that failed to load.
std::optional<std::string> describe(const std::string& name, std::vector<std::string>& errors);

// The parameter reference of every plugin and kernel block as one Markdown page.
std::string parameter_reference_markdown(std::vector<std::string>& errors);
// One Markdown page per plugin and kernel block, (path, content), the index first.
std::vector<std::pair<std::string, std::string>> reference_pages(std::vector<std::string>& errors);

}  // namespace fracdem::catalog
