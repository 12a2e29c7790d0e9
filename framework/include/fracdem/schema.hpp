#pragma once
// A plugin declares each parameter once, here; validation of scene files,
// `fracdem plugins --describe` and the parameter reference in docs/ all read
// the same declaration (the YADE habit, STYLE.md).

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fracdem {

enum class ParamType {
  Number,        // a real number
  Integer,       // a whole number
  Boolean,       // true / false
  String,        // text, optionally one of a list of choices
  Vec2,          // [a, b]
  Distribution,  // a number (constant) or {weibull: {scale: τ, shape: m}}
  Group,         // particle selector {x_below:, x_above:, y_below:, y_above:, all:}
  List,          // a list of maps, each checked against its own Schema (ParamSpec::item)
};

const char* to_string(ParamType t);

struct Vec2 {
  double x = 0, y = 0;
};

// A per-element threshold: constant or Weibull distributed (docs/physics.md
// "Weibull thresholds").
struct Distribution {
  enum Kind { Constant, Weibull } kind = Constant;
  double value = 0;  // Constant
  double scale = 0;  // Weibull τ
  double shape = 0;  // Weibull m
  double mean() const;
};

// Selects particles by reference position; all given bounds must hold.
struct GroupSelector {
  std::optional<double> x_below, x_above, y_below, y_above;
  bool all = false;
  // A named group of the generator (GeneratedModel::group_names), e.g. "rails";
  // with bounds too, a particle must be in both. Resolved by select_members().
  std::string name;
  // The positional part only; select_members() adds the name.
  bool contains(double x, double y) const {
    if (all) return true;
    if (x_below && !(x < *x_below)) return false;
    if (x_above && !(x > *x_above)) return false;
    if (y_below && !(y < *y_below)) return false;
    if (y_above && !(y > *y_above)) return false;
    return true;
  }
};

class Params;
class Schema;

// The value of a List parameter: one validated Params per entry, in scene order.
// Its special members are defined after Params (below): defaulted here, clang
// would instantiate vector<Params>'s destructor while Params is incomplete.
struct ParamList {
  ParamList();
  ParamList(const ParamList&);
  ParamList(ParamList&&) noexcept;
  ParamList& operator=(const ParamList&);
  ParamList& operator=(ParamList&&) noexcept;
  ~ParamList();
  std::vector<Params> items;
};

using ParamValue = std::variant<double, std::int64_t, bool, std::string, Vec2, Distribution, GroupSelector, ParamList>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Number;
  std::string unit;  // SI unit or "1"; empty for non-physical values
  std::string doc;   // one line
  bool required = false;
  std::optional<ParamValue> default_value;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;  // String only
  std::shared_ptr<const Schema> item;  // List only: the schema of every entry
};

// Fluent builder: s.number("E").unit("Pa").required().positive().doc("...").
class ParamBuilder {
 public:
  explicit ParamBuilder(ParamSpec& s) : s_(s) {}
  ParamBuilder& unit(std::string u) { s_.unit = std::move(u); return *this; }
  ParamBuilder& doc(std::string d) { s_.doc = std::move(d); return *this; }
  ParamBuilder& required() { s_.required = true; return *this; }
  ParamBuilder& optional() { s_.required = false; return *this; }
  ParamBuilder& fallback(ParamValue v) { s_.default_value = std::move(v); return *this; }
  ParamBuilder& min(double v, bool exclusive = false) { s_.min = v; s_.min_exclusive = exclusive; return *this; }
  ParamBuilder& max(double v, bool exclusive = false) { s_.max = v; s_.max_exclusive = exclusive; return *this; }
  ParamBuilder& positive() { return min(0.0, true); }
  ParamBuilder& non_negative() { return min(0.0, false); }
  ParamBuilder& choices(std::vector<std::string> c) { s_.choices = std::move(c); return *this; }

 private:
  ParamSpec& s_;
};

class Schema {
 public:
  ParamBuilder number(const std::string& name) { return add(name, ParamType::Number); }
  ParamBuilder integer(const std::string& name) { return add(name, ParamType::Integer); }
  ParamBuilder boolean(const std::string& name) { return add(name, ParamType::Boolean); }
  ParamBuilder string(const std::string& name) { return add(name, ParamType::String); }
  ParamBuilder vec2(const std::string& name) { return add(name, ParamType::Vec2); }
  ParamBuilder distribution(const std::string& name) { return add(name, ParamType::Distribution); }
  ParamBuilder group(const std::string& name) { return add(name, ParamType::Group); }
  // A list of sub-blocks, each a map validated against the schema `fill` declares:
  //   s.list("materials", [](Schema& m) { m.group("group").required(); m.number("E")...; })
  //       .fallback(ParamList{}).doc("...");
  // Read with Params::list(name). Without a fallback an absent list is absent (has() false).
  template <class Fill>
  ParamBuilder list(const std::string& name, Fill&& fill) {
    auto sub = std::make_shared<Schema>();
    fill(*sub);
    ParamBuilder b = add(name, ParamType::List);
    params_.back().item = std::move(sub);
    return b;
  }

  // Exactly one of these optional parameters must be given (e.g. k or E).
  void exactly_one_of(std::vector<std::string> names) { one_of_.push_back(std::move(names)); }
  // If `name` is given, every one of `others` must be given too.
  void together(std::string name, std::vector<std::string> others) {
    together_.emplace_back(std::move(name), std::move(others));
  }

  const std::vector<ParamSpec>& params() const { return params_; }
  const std::vector<std::vector<std::string>>& one_of() const { return one_of_; }
  const std::vector<std::pair<std::string, std::vector<std::string>>>& together_rules() const {
    return together_;
  }
  const ParamSpec* find(const std::string& name) const {
    for (auto& p : params_)
      if (p.name == name) return &p;
    return nullptr;
  }

 private:
  ParamBuilder add(const std::string& name, ParamType t) {
    params_.push_back(ParamSpec{});
    params_.back().name = name;
    params_.back().type = t;
    return ParamBuilder(params_.back());
  }
  std::vector<ParamSpec> params_;
  std::vector<std::vector<std::string>> one_of_;
  std::vector<std::pair<std::string, std::vector<std::string>>> together_;
};

// Validated parameter values of one scene block: every value has been checked
// against its ParamSpec; defaults are filled in.
class Params {
 public:
  Params() = default;
  explicit Params(std::string where) : where_(std::move(where)) {}

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  double number(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  Vec2 vec2(const std::string& name) const;
  const Distribution& distribution(const std::string& name) const;
  const GroupSelector& group(const std::string& name) const;
  // The entries of a List parameter, each with its own where() ("contacts[0].materials[1]").
  const std::vector<Params>& list(const std::string& name) const;

  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  const std::map<std::string, ParamValue>& values() const { return values_; }
  // Where this block sits in the scene ("bonds[0] (central_spring)"), for messages.
  const std::string& where() const { return where_; }

 private:
  const ParamValue& get(const std::string& name) const;
  std::string where_;
  std::map<std::string, ParamValue> values_;
};

inline ParamList::ParamList() = default;
inline ParamList::ParamList(const ParamList&) = default;
inline ParamList::ParamList(ParamList&&) noexcept = default;
inline ParamList& ParamList::operator=(const ParamList&) = default;
inline ParamList& ParamList::operator=(ParamList&&) noexcept = default;
inline ParamList::~ParamList() = default;

}  // namespace fracdem
