// SceneValue (fracdem/scene_value.hpp) and its conversion to the tree the
// scene loader reads.

#include <cstdio>
#include <cstdlib>

#include "scene.hpp"

namespace fracdem {

SceneValue& SceneValue::operator[](const std::string& key) {
  if (is_null()) v_ = Map{};
  auto& m = std::get<Map>(v_);
  for (auto& [k, v] : m)
    if (k == key) return v;
  m.emplace_back(key, SceneValue{});
  return m.back().second;
}

void SceneValue::push_back(SceneValue item) {
  if (is_null()) v_ = List{};
  std::get<List>(v_).push_back(std::move(item));
}

namespace {

// The shortest decimal that reads back as the same double, so the resolved
// scene shows 0.05 and not 0.050000000000000003.
std::string number_text(double v) {
  char b[32];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  std::string s = b;
  // A whole double stays a real number for the schema ("2" would read as an integer: fine
  // for a number key; but an integer key given a double must still be refused).
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

YAML::Node scene_value_to_yaml(const SceneValue& v) {
  using K = SceneValue::Kind;
  switch (v.kind()) {
    case K::null: return YAML::Node(YAML::NodeType::Null);
    case K::boolean: return YAML::Node(v.as_bool() ? "true" : "false");
    case K::integer: return YAML::Node(std::to_string(v.as_integer()));
    case K::number: return YAML::Node(number_text(v.as_number()));
    case K::string: return YAML::Node(v.as_string());
    case K::list: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (const auto& item : v.items()) n.push_back(scene_value_to_yaml(item));
      return n;
    }
    case K::map: {
      YAML::Node n(YAML::NodeType::Map);
      for (const auto& [key, item] : v.entries()) n[key] = scene_value_to_yaml(item);
      return n;
    }
  }
  return YAML::Node();
}

}  // namespace fracdem
