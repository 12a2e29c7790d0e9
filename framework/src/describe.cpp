#include "describe.hpp"

#include <cstdio>
#include <cstdlib>

#include "param_parse.hpp"
#include "scene.hpp"

namespace fracdem {

// The shortest decimal that reads back as the same double: 0.9, not 0.90000000000000002.
static std::string shortest(double v) {
  char b[32];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

std::string default_text(const ParamSpec& s) {
  if (s.required) return "required";
  if (s.default_value && std::holds_alternative<double>(*s.default_value)) return shortest(std::get<double>(*s.default_value));
  if (s.default_value) return value_text(*s.default_value);
  return "optional";
}

// `indent` grows by four for the keys of a list's entries.
static std::string schema_text(const Schema& schema, const std::string& indent = "  ") {
  std::string o;
  for (auto& s : schema.params()) {
    o += indent + s.name + ": " + expected_text(s) + "; " + default_text(s) + "\n" + indent + "    " + s.doc + "\n";
    if (s.type == ParamType::List && s.item) {
      o += indent + "    each entry:\n";
      o += schema_text(*s.item, indent + "    ");
    }
  }
  for (auto& g : schema.one_of()) o += indent + "(give exactly one of: " + join(g) + ")\n";
  return o;
}

std::string describe_plugin(const PluginInfo& p) {
  std::string o = p.family() + "/" + p.name() + " " + p.descriptor->version + ": " + p.descriptor->summary + "\n";
  o += "  library: " + p.library + "\nparameters:\n";
  if (p.schema.params().empty()) o += "  (none)\n";
  return o + schema_text(p.schema);
}

// The kernel's own scene blocks and their schemas, in the order the docs list them.
const std::vector<std::pair<const char*, void (*)(Schema&)>>& kernel_blocks() {
  static const std::vector<std::pair<const char*, void (*)(Schema&)>> b = {
      {"stop", describe_stop},           {"measure", describe_measure}, {"quasi_static", describe_quasi_static},
      {"neighbors", describe_neighbors}, {"gravity", describe_gravity}, {"checkpoint", describe_checkpoint}};
  return b;
}

bool is_kernel_block(const std::string& name) {
  for (auto& [n, f] : kernel_blocks())
    if (name == n) return true;
  return false;
}

std::string describe_kernel_block(const std::string& name) {
  Schema s;
  for (auto& [n, f] : kernel_blocks())
    if (name == n) f(s);
  return name + " (kernel block)\nparameters:\n" + schema_text(s);
}

std::string md_escape(std::string s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

// `prefix` names the keys of a list's entries by their list ("materials[].E").
std::string md_table(const Schema& schema, const std::string& prefix) {
  std::string o = "| key | type | unit | default | description |\n|---|---|---|---|---|\n";
  std::string lists;
  for (auto& s : schema.params()) {
    std::string type = expected_text(s);
    if (!s.unit.empty() && s.unit != "1") {
      const std::string u = " (" + s.unit + ")";
      if (type.size() >= u.size() && type.compare(type.size() - u.size(), u.size(), u) == 0)
        type.resize(type.size() - u.size());
    }
    o += "| `" + prefix + s.name + "` | " + md_escape(type) + " | " + md_escape(s.unit.empty() ? "-" : s.unit) +
         " | " + md_escape(default_text(s)) + " | " + md_escape(s.doc) + " |\n";
    if (s.type == ParamType::List && s.item)
      lists += "\nEach entry of `" + prefix + s.name + "` is a map with these keys:\n\n" +
               md_table(*s.item, prefix + s.name + "[].");
  }
  for (auto& g : schema.one_of()) o += "\nGive exactly one of: `" + join(g, "`, `") + "`.\n";
  return o + lists;
}

std::string parameter_reference_markdown(const std::vector<const PluginInfo*>& plugins) {
  std::string o =
      "# Parameter reference\n\n"
      "Generated from the plugin schemas by `fracdem plugins --markdown`; a test checks that this file\n"
      "matches them. Do not edit by hand: rebuild and run `scripts/gen-docs`.\n";
  std::string fam;
  for (auto* p : plugins) {
    if (p->family() != fam) o += "\n## " + (fam = p->family()) + "\n";
    o += "\n### `" + p->name() + "` (" + p->descriptor->version + ")\n\n" + md_escape(p->descriptor->summary) +
         "\n\n" + (p->schema.params().empty() ? std::string("No parameters.\n") : md_table(p->schema));
  }
  for (auto& [k, f] : kernel_blocks()) {
    Schema s;
    f(s);
    o += "\n## kernel block `" + std::string(k) + "`\n\n" + md_table(s);
  }
  return o;
}

}  // namespace fracdem
