#include "fracdem/schema.hpp"

#include <cmath>
#include <stdexcept>

#include "fracdem/world.hpp"

namespace fracdem {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Number: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::Vec2: return "vector [x, y]";
    case ParamType::Distribution: return "number or {weibull: {scale, shape}}";
    case ParamType::Group: return "group {x_below, x_above, y_below, y_above, all}";
    case ParamType::List: return "list of maps";
  }
  return "?";
}


double Distribution::mean() const {
  if (kind == Constant) return value;
  return scale * std::tgamma(1.0 + 1.0 / shape);
}

const ParamValue& Params::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw std::logic_error(where_ + ": parameter '" + name + "' was read but is not set (plugin bug: "
                           "declare it with a default or check has() first)");
  return it->second;
}

template <class T>
static const T& as(const ParamValue& v, const std::string& where, const std::string& name) {
  if (auto* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error(where + ": parameter '" + name + "' read with the wrong type (plugin bug)");
}

double Params::number(const std::string& n) const {
  const auto& v = get(n);
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return as<double>(v, where_, n);
}
std::int64_t Params::integer(const std::string& n) const { return as<std::int64_t>(get(n), where_, n); }
bool Params::boolean(const std::string& n) const { return as<bool>(get(n), where_, n); }
const std::string& Params::string(const std::string& n) const { return as<std::string>(get(n), where_, n); }
Vec2 Params::vec2(const std::string& n) const { return as<Vec2>(get(n), where_, n); }
const Distribution& Params::distribution(const std::string& n) const {
  return as<Distribution>(get(n), where_, n);
}
const GroupSelector& Params::group(const std::string& n) const {
  return as<GroupSelector>(get(n), where_, n);
}
const std::vector<Params>& Params::list(const std::string& n) const { return as<ParamList>(get(n), where_, n).items; }

}  // namespace fracdem
