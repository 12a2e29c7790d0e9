#include "param_parse.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "diagnostics.hpp"

namespace fracdem {

std::string describe_node(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing (an empty value)";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  return "'" + n.Scalar() + "'";
}

static std::string num_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

static std::string bounds_text(const ParamSpec& s) {
  std::string t;
  const bool lo = std::isfinite(s.min), hi = std::isfinite(s.max);
  if (lo && hi)
    t = " in " + std::string(s.min_exclusive ? "(" : "[") + num_text(s.min) + ", " + num_text(s.max) +
        (s.max_exclusive ? ")" : "]");
  else if (lo)
    t = std::string(s.min_exclusive ? " > " : " >= ") + num_text(s.min);
  else if (hi)
    t = std::string(s.max_exclusive ? " < " : " <= ") + num_text(s.max);
  return t;
}

std::string expected_text(const ParamSpec& s) {
  std::string t;
  switch (s.type) {
    case ParamType::Number: t = "a number" + bounds_text(s); break;
    case ParamType::Integer: t = "a whole number" + bounds_text(s); break;
    case ParamType::Boolean: t = "true or false"; break;
    case ParamType::String:
      t = s.choices.empty() ? "text" : "one of " + join(s.choices);
      break;
    case ParamType::Vec2: t = "a list [x, y] of two numbers"; break;
    case ParamType::Distribution:
      t = "a number" + bounds_text(s) + " or {weibull: {scale: τ, shape: m}}";
      break;
    case ParamType::Group: t = "a group such as {x_below: 0.5} (keys name, x_below, x_above, y_below, y_above, all)"; break;
    case ParamType::List: {
      std::vector<std::string> keys;
      if (s.item)
        for (auto& p : s.item->params()) keys.push_back(p.name);
      t = "a list of maps, each with the keys " + join(keys);
      return t;  // the unit belongs to the entries' keys
    }
  }
  if (!s.unit.empty() && s.unit != "1") t += " (" + s.unit + ")";
  return t;
}

static bool scalar_number(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  return YAML::convert<double>::decode(n, out) && std::isfinite(out);  // .inf and .nan are no numbers here
}

static bool in_bounds(const ParamSpec& s, double v) {
  if (s.min_exclusive ? !(v > s.min) : !(v >= s.min)) return false;
  if (s.max_exclusive ? !(v < s.max) : !(v <= s.max)) return false;
  return true;
}

static std::optional<double> number_at(const ParamSpec& s, const YAML::Node& n, const std::string& path,
                                       const Report& report) {
  double v;
  if (!scalar_number(n, v)) {
    report(n, path, "expected " + expected_text(s) + ", found " + describe_node(n));
    return std::nullopt;
  }
  if (!in_bounds(s, v)) {
    report(n, path, "value out of range: expected " + expected_text(s) + ", found " + num_text(v));
    return std::nullopt;
  }
  return v;
}

static bool has_duplicates(const YAML::Node& map, const std::string& path, const Report& report) {
  std::set<std::string> keys;
  bool dup = false;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!keys.insert(k).second) {
      report(it->first, path.empty() ? k : path + "." + k, "duplicate key '" + k + "' (each key may appear once)");
      dup = true;
    }
  }
  return dup;
}

static std::optional<ParamValue> parse_distribution(const ParamSpec& s, const YAML::Node& n,
                                                    const std::string& path, const Report& report) {
  if (n.IsScalar()) {
    auto v = number_at(s, n, path, report);
    if (!v) return std::nullopt;
    Distribution d;
    d.kind = Distribution::Constant;
    d.value = *v;
    return d;
  }
  if (!n.IsMap() || n.size() != 1) {
    report(n, path, "expected " + expected_text(s) + ", found " + describe_node(n));
    return std::nullopt;
  }
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node body = n.begin()->second;
  if (kind == "constant") {
    auto v = number_at(s, body, path + ".constant", report);
    if (!v) return std::nullopt;
    Distribution d;
    d.value = *v;
    return d;
  }
  if (kind != "weibull") {
    std::string msg = "unknown distribution '" + kind + "'";
    const std::string near = nearest_name(kind, {"weibull", "constant"});
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    report(n.begin()->first, path + "." + kind, msg + "; expected weibull or constant");
    return std::nullopt;
  }
  const std::string wp = path + ".weibull";
  if (!body.IsMap()) {
    report(body, wp, "expected {scale: τ, shape: m}, found " + describe_node(body));
    return std::nullopt;
  }
  if (has_duplicates(body, wp, report)) return std::nullopt;
  Distribution d;
  d.kind = Distribution::Weibull;
  bool ok = true, got_scale = false, got_shape = false;
  ParamSpec pos;
  pos.type = ParamType::Number;
  pos.min = 0;
  pos.min_exclusive = true;
  for (auto it = body.begin(); it != body.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k == "scale" || k == "shape") {
      pos.unit = k == "scale" ? s.unit : "1";
      auto v = number_at(pos, it->second, wp + "." + k, report);
      if (!v) { ok = false; continue; }
      (k == "scale" ? d.scale : d.shape) = *v;
      (k == "scale" ? got_scale : got_shape) = true;
    } else {
      std::string msg = "unknown key '" + k + "'";
      const std::string near = nearest_name(k, {"scale", "shape"});
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      report(it->first, wp + "." + k, msg + "; expected scale and shape");
      ok = false;
    }
  }
  if (ok && (!got_scale || !got_shape)) {
    const std::string missing = !got_scale && !got_shape ? "keys 'scale' and 'shape'"
                                : got_scale              ? "key 'shape'"
                                                         : "key 'scale'";
    report(body, wp, "missing required " + missing + " of the Weibull distribution (P(x) = 1 - exp(-(x/scale)^shape))");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return d;
}

static std::optional<ParamValue> parse_group(const ParamSpec& s, const YAML::Node& n, const std::string& path,
                                             const Report& report) {
  if (!n.IsMap() || n.size() == 0) {
    report(n, path, "expected " + expected_text(s) + ", found " + describe_node(n));
    return std::nullopt;
  }
  if (has_duplicates(n, path, report)) return std::nullopt;
  static const std::vector<std::string> keys = {"name", "x_below", "x_above", "y_below", "y_above", "all"};
  GroupSelector g;
  bool ok = true;
  ParamSpec num;
  num.type = ParamType::Number;
  num.unit = "m";
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    const std::string kp = path + "." + k;
    if (k == "all") {
      bool b = false;
      if (!it->second.IsScalar() || !YAML::convert<bool>::decode(it->second, b)) {
        report(it->second, kp, "expected true or false, found " + describe_node(it->second));
        ok = false;
      }
      g.all = b;
      continue;
    }
    if (k == "name") {
      if (!it->second.IsScalar() || it->second.Scalar().empty()) {
        report(it->second, kp, "expected the name of a particle group of the model, found " + describe_node(it->second));
        ok = false;
      } else {
        g.name = it->second.Scalar();
      }
      continue;
    }
    auto slot = k == "x_below" ? &g.x_below : k == "x_above" ? &g.x_above : k == "y_below" ? &g.y_below
              : k == "y_above" ? &g.y_above : nullptr;
    if (!slot) {
      std::string msg = "unknown group key '" + k + "'";
      const std::string near = nearest_name(k, keys);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      report(it->first, kp, msg + "; expected " + join(keys));
      ok = false;
      continue;
    }
    auto v = number_at(num, it->second, kp, report);
    if (!v) { ok = false; continue; }
    *slot = *v;
  }
  if (ok && !g.all && g.name.empty() && !g.x_below && !g.x_above && !g.y_below && !g.y_above) {
    report(n, path, "expected a name, bounds (x_below, x_above, y_below, y_above) or all: true, found a group that "
                    "names none: it would select every particle");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return g;
}

static std::optional<ParamValue> parse_list(const ParamSpec& s, const YAML::Node& n, const std::string& path,
                                            const Report& report) {
  if (!n.IsSequence()) {
    report(n, path, "expected " + expected_text(s) + ", found " + describe_node(n));
    return std::nullopt;
  }
  static const Schema kNone;
  const Schema& item = s.item ? *s.item : kNone;
  std::vector<std::string> keys;
  for (auto& p : item.params()) keys.push_back(p.name);
  const std::string owner = "a '" + s.name + "' entry";
  ParamList out;
  bool ok = true;
  std::size_t errors = 0;
  const Report counting = [&](const YAML::Node& at, const std::string& p, const std::string& msg) {
    ++errors;
    report(at, p, msg);
  };
  for (std::size_t k = 0; k < n.size(); ++k) {
    const YAML::Node e = n[k];
    const std::string ep = path + "[" + std::to_string(k) + "]";
    if (!e.IsMap()) {
      report(e, ep, "expected " + owner + ": a map with the keys " + join(keys) + ", found " + describe_node(e));
      ok = false;
      continue;
    }
    errors = 0;
    Params p = parse_map(e, item, ep, owner, {}, counting);
    if (errors) ok = false;
    else out.items.push_back(std::move(p));
  }
  if (!ok) return std::nullopt;
  return out;
}

Params parse_map(const YAML::Node& map, const Schema& schema, const std::string& path, const std::string& owner,
                 const std::vector<std::string>& reserved, const Report& report) {
  Params p(path);
  has_duplicates(map, path, report);
  std::vector<std::string> valid;
  for (auto& s : schema.params()) valid.push_back(s.name);
  std::set<std::string> given;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string k = it->first.Scalar();
    const std::string kp = path + "." + k;
    if (std::find(reserved.begin(), reserved.end(), k) != reserved.end()) continue;
    const ParamSpec* spec = schema.find(k);
    if (!spec) {
      std::vector<std::string> all = valid;
      all.insert(all.end(), reserved.begin(), reserved.end());
      std::string msg = "unknown key '" + k + "' for " + owner;
      const std::string near = nearest_name(k, all);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      msg += all.empty() ? "; it takes no parameters" : "; valid keys: " + join(all);
      report(it->first, kp, msg);
      continue;
    }
    if (!given.insert(k).second) continue;  // duplicate, reported above
    if (auto v = parse_param(*spec, it->second, kp, report)) p.set(k, *v);
  }
  for (auto& s : schema.params()) {
    if (given.count(s.name)) continue;
    if (s.required)
      report(map, path, "missing required parameter '" + s.name + "' of " + owner + ": " + s.doc + " (expected " +
                            expected_text(s) + ")");
    else if (s.default_value)
      p.set(s.name, *s.default_value);
  }
  for (auto& group : schema.one_of()) {
    std::vector<std::string> present;
    for (auto& n : group)
      if (given.count(n)) present.push_back(n);
    if (present.size() != 1)
      report(map, path, "expected exactly one of " + join(group, ", ") + " for " + owner + ", found " +
                            (present.empty() ? std::string("none") : join(present, " and ")));
  }
  for (auto& [name, others] : schema.together_rules()) {
    if (!given.count(name)) continue;
    for (auto& o : others)
      if (!given.count(o))
        report(map, path, "'" + name + "' needs '" + o + "' as well for " + owner + ": " +
                              (schema.find(o) ? schema.find(o)->doc : std::string()));
  }
  return p;
}

std::optional<ParamValue> parse_param(const ParamSpec& s, const YAML::Node& n, const std::string& path,
                                      const Report& report) {
  switch (s.type) {
    case ParamType::Number: {
      auto v = number_at(s, n, path, report);
      if (!v) return std::nullopt;
      return *v;
    }
    case ParamType::Integer: {
      double v;
      if (!scalar_number(n, v) || v != std::floor(v) || std::fabs(v) > 9.0e15) {
        report(n, path, "expected " + expected_text(s) + ", found " + describe_node(n));
        return std::nullopt;
      }
      if (!in_bounds(s, v)) {
        report(n, path, "value out of range: expected " + expected_text(s) + ", found " + num_text(v));
        return std::nullopt;
      }
      return static_cast<std::int64_t>(v);
    }
    case ParamType::Boolean: {
      bool b;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) {
        report(n, path, "expected true or false, found " + describe_node(n));
        return std::nullopt;
      }
      return b;
    }
    case ParamType::String: {
      if (!n.IsScalar()) {
        report(n, path, "expected " + expected_text(s) + ", found " + describe_node(n));
        return std::nullopt;
      }
      const std::string v = n.Scalar();
      if (!s.choices.empty()) {
        bool ok = false;
        for (auto& c : s.choices) ok |= (c == v);
        if (!ok) {
          std::string msg = "expected one of " + join(s.choices) + ", found '" + v + "'";
          const std::string near = nearest_name(v, s.choices);
          if (!near.empty()) msg += " (did you mean '" + near + "'?)";
          report(n, path, msg);
          return std::nullopt;
        }
      }
      return v;
    }
    case ParamType::Vec2: {
      double a, b;
      if (!n.IsSequence() || n.size() != 2 || !scalar_number(n[0], a) || !scalar_number(n[1], b)) {
        report(n, path, "expected " + expected_text(s) + ", found " + describe_node(n));
        return std::nullopt;
      }
      return Vec2{a, b};
    }
    case ParamType::Distribution: return parse_distribution(s, n, path, report);
    case ParamType::Group: return parse_group(s, n, path, report);
    case ParamType::List: return parse_list(s, n, path, report);
  }
  return std::nullopt;
}

YAML::Node to_yaml(const ParamValue& v, const ParamSpec* spec) {
  YAML::Node n;
  if (auto* l = std::get_if<ParamList>(&v)) {
    n = YAML::Node(YAML::NodeType::Sequence);
    for (auto& e : l->items) {
      YAML::Node m(YAML::NodeType::Map);
      if (spec && spec->item) {
        for (auto& s : spec->item->params()) {
          auto it = e.values().find(s.name);
          if (it != e.values().end()) m[s.name] = to_yaml(it->second, &s);
        }
      } else {
        for (auto& [k, val] : e.values()) m[k] = to_yaml(val);
      }
      m.SetStyle(YAML::EmitterStyle::Flow);
      n.push_back(m);
    }
    if (l->items.empty()) n.SetStyle(YAML::EmitterStyle::Flow);
    return n;
  }
  if (auto* d = std::get_if<double>(&v)) n = *d;
  else if (auto* i = std::get_if<std::int64_t>(&v)) n = *i;
  else if (auto* b = std::get_if<bool>(&v)) n = *b;
  else if (auto* s = std::get_if<std::string>(&v)) n = *s;
  else if (auto* p = std::get_if<Vec2>(&v)) {
    n.push_back(p->x);
    n.push_back(p->y);
    n.SetStyle(YAML::EmitterStyle::Flow);
  } else if (auto* dist = std::get_if<Distribution>(&v)) {
    if (dist->kind == Distribution::Constant) n = dist->value;
    else {
      n["weibull"]["scale"] = dist->scale;
      n["weibull"]["shape"] = dist->shape;
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
  } else if (auto* g = std::get_if<GroupSelector>(&v)) {
    if (!g->name.empty()) n["name"] = g->name;
    if (g->all) n["all"] = true;
    if (g->x_below) n["x_below"] = *g->x_below;
    if (g->x_above) n["x_above"] = *g->x_above;
    if (g->y_below) n["y_below"] = *g->y_below;
    if (g->y_above) n["y_above"] = *g->y_above;
    n.SetStyle(YAML::EmitterStyle::Flow);
  }
  return n;
}

std::string value_text(const ParamValue& v) {
  YAML::Emitter e;
  e << to_yaml(v);
  return e.c_str();
}

}  // namespace fracdem
