#pragma once
// docs/reference/: one Markdown page per plugin and per kernel block, from the
// schemas (`fracdem plugins --reference DIR`, written by scripts/gen-docs and
// checked by tests/scenes/test_docs.cpp), plus an index.

#include <string>
#include <utility>
#include <vector>

#include "plugin_catalog.hpp"

namespace fracdem {

// (path relative to the reference folder, content), index first.
std::vector<std::pair<std::string, std::string>> reference_pages(const std::vector<const PluginInfo*>& plugins);

}  // namespace fracdem
