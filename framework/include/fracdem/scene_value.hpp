#pragma once
// A scene built in code: the same tree a scene file holds (maps, lists,
// scalars), with the same schema, defaults and errors. Errors of such a scene
// are located by their key path ("bonds[0].E"), since it has no lines.
//
//   using V = fracdem::SceneValue;
//   V scene = V::map({{"fracdem", 1}, {"seed", 7},
//                     {"model", V::map({{"type", "triangular_lattice"}, {"nx", 20}, {"ny", 10}})},
//                     ...});
//   auto checked = fracdem::CheckedScene::from_value(scene, "tension (built in code)");

#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fracdem {

class SceneValue {
 public:
  using List = std::vector<SceneValue>;
  using Map = std::vector<std::pair<std::string, SceneValue>>;  // in the order given
  enum class Kind { null, boolean, integer, number, string, list, map };

  SceneValue() = default;  // null
  SceneValue(bool b) : v_(b) {}
  SceneValue(int i) : v_(static_cast<std::int64_t>(i)) {}
  SceneValue(long i) : v_(static_cast<std::int64_t>(i)) {}
  SceneValue(long long i) : v_(static_cast<std::int64_t>(i)) {}
  SceneValue(unsigned u) : v_(static_cast<std::int64_t>(u)) {}
  SceneValue(double d) : v_(d) {}
  SceneValue(const char* s) : v_(std::string(s)) {}
  SceneValue(std::string s) : v_(std::move(s)) {}
  SceneValue(List l) : v_(std::move(l)) {}
  SceneValue(Map m) : v_(std::move(m)) {}
  static SceneValue list(std::initializer_list<SceneValue> items) { return SceneValue(List(items)); }
  static SceneValue map(std::initializer_list<std::pair<std::string, SceneValue>> entries) {
    return SceneValue(Map(entries.begin(), entries.end()));
  }

  Kind kind() const { return static_cast<Kind>(v_.index()); }
  bool is_null() const { return kind() == Kind::null; }
  // Typed reads; the wrong kind throws std::bad_variant_access.
  bool as_bool() const { return std::get<bool>(v_); }
  std::int64_t as_integer() const { return std::get<std::int64_t>(v_); }
  double as_number() const { return std::get<double>(v_); }
  const std::string& as_string() const { return std::get<std::string>(v_); }
  const List& items() const { return std::get<List>(v_); }
  const Map& entries() const { return std::get<Map>(v_); }

  // A map's value for `key`, added (null) if absent; a null value becomes a map.
  SceneValue& operator[](const std::string& key);
  // Appends to a list; a null value becomes a list.
  void push_back(SceneValue item);

 private:
  std::variant<std::monostate, bool, std::int64_t, double, std::string, List, Map> v_;
};

}  // namespace fracdem
