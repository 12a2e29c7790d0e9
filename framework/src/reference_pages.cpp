#include "reference_pages.hpp"

#include "describe.hpp"
#include "fracdem/families.hpp"
#include "param_parse.hpp"

namespace fracdem {

namespace {

// The block with its required keys, each with what it expects: a start a
// user can fill in (optional keys are in the table below it).
std::string skeleton(const PluginInfo& p, const FamilyInfo& u) {
  const bool list = u.count == Multiplicity::list;
  const std::string ind = list ? "    " : "  ";
  std::string o = "```yaml\n" + std::string(u.scene_key) + ":\n" + (list ? "  - " : "  ") + "type: " + p.name() + "\n";
  for (const auto& s : p.schema.params()) {
    bool first_of_group = false;
    std::string others;
    for (const auto& g : p.schema.one_of())
      if (!g.empty() && g.front() == s.name) {
        first_of_group = true;
        for (std::size_t k = 1; k < g.size(); ++k) others += (k > 1 ? ", " : "") + g[k];
      }
    if (!s.required && !first_of_group) continue;
    o += ind + s.name + ": …" + std::string(s.name.size() < 12 ? 12 - s.name.size() : 1, ' ') + "# " +
         expected_text(s) + (first_of_group ? "; or give " + others + " instead" : "") + "\n";
  }
  return o + "```\n";
}

std::string plugin_page(const PluginInfo& p) {
  const FamilyInfo* u = find_family(p.family());
  std::string o = "# `" + p.name() + "`: " + (u ? u->title : p.family()) + "\n\n" + p.descriptor->summary + "\n\n";
  o += "Family `" + p.family() + "`, version " + p.descriptor->version + ". ";
  if (u) {
    o += std::string("In a scene it goes under `") + u->scene_key + ":`" +
         (u->count == Multiplicity::list ? " (a list: several blocks may use it)" : "") + "; the required keys:\n\n" +
         skeleton(p, *u);
  } else {
    o += "\n";
  }
  o += "\n## Parameters\n\n";
  o += p.schema.params().empty() ? std::string("No parameters.\n") : md_table(p.schema);
  o += "\nGenerated from the plugin's schema by `fracdem plugins --reference`; `fracdem plugins --describe " +
       p.name() + "` prints the same. A plugin shipped with fracdem has its reference test in `tests/reference/" +
       p.family() + "/" + p.name() + "*.yaml` of the source tree.\n";
  return o;
}

std::string kernel_page(const char* name, void (*describe)(Schema&)) {
  Schema s;
  describe(s);
  return std::string("# `") + name + ":`: kernel block\n\nA block of the scene the kernel reads itself (no plugin).\n\n" +
         "## Parameters\n\n" + md_table(s) +
         "\nGenerated from the kernel's schema by `fracdem plugins --reference`.\n";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> reference_pages(const std::vector<const PluginInfo*>& plugins) {
  std::vector<std::pair<std::string, std::string>> pages;
  std::string index =
      "# Plugin reference\n\n"
      "One page per plugin and per kernel block: what it is, where it goes in a scene, every parameter\n"
      "with its type, unit, default and meaning. Generated from the schemas by `scripts/gen-docs`\n"
      "(`fracdem plugins --reference docs/reference`); a test checks that these pages match the build.\n"
      "Do not edit by hand. All parameters on one page: [../parameters.md](../parameters.md).\n";
  std::string fam;
  for (const PluginInfo* p : plugins) {
    if (p->family() != fam) {
      fam = p->family();
      index += "\n## " + fam + "\n\n| plugin | version | summary |\n|---|---|---|\n";
    }
    const std::string path = p->family() + "/" + p->name() + ".md";
    index += "| [`" + p->name() + "`](" + path + ") | " + p->descriptor->version + " | " +
             md_escape(p->descriptor->summary) + " |\n";
    pages.emplace_back(path, plugin_page(*p));
  }
  index += "\n## kernel blocks\n\n";
  for (const auto& [name, describe] : kernel_blocks()) {
    const std::string path = std::string("kernel/") + name + ".md";
    index += "- [`" + std::string(name) + ":`](" + path + ")\n";
    pages.emplace_back(path, kernel_page(name, describe));
  }
  pages.insert(pages.begin(), {"README.md", index});
  return pages;
}

}  // namespace fracdem
