// The public catalog API (fracdem/catalog.hpp) over the plugin loader.

#include "fracdem/catalog.hpp"

#include "describe.hpp"
#include "plugin_catalog.hpp"
#include "reference_pages.hpp"

namespace fracdem::catalog {

Listing list_plugins() {
  PluginCatalog cat;
  Listing l;
  l.dirs = cat.dirs();
  for (const PluginInfo* p : cat.load_all(l.errors))
    l.plugins.push_back({p->family(), p->name(), p->descriptor->version, p->descriptor->summary, p->library});
  return l;
}

std::optional<std::string> describe(const std::string& name, std::vector<std::string>& errors) {
  PluginCatalog cat;
  std::string text;
  bool found = false;
  for (const PluginInfo* p : cat.load_all(errors))
    if (name == p->name() || name == p->family() + "/" + p->name()) {
      text += describe_plugin(*p);
      found = true;
    }
  if (is_kernel_block(name)) {
    text += describe_kernel_block(name);
    found = true;
  }
  if (!found) return std::nullopt;
  return text;
}

std::string parameter_reference_markdown(std::vector<std::string>& errors) {
  PluginCatalog cat;
  return fracdem::parameter_reference_markdown(cat.load_all(errors));
}

std::vector<std::pair<std::string, std::string>> reference_pages(std::vector<std::string>& errors) {
  PluginCatalog cat;
  return fracdem::reference_pages(cat.load_all(errors));
}

}  // namespace fracdem::catalog
