#include "json.hpp"

#include <cmath>

namespace fracdem {

nlohmann::ordered_json yaml_to_json(const YAML::Node& n) {
  using J = nlohmann::ordered_json;
  if (n.IsMap()) {
    J o = J::object();
    for (auto it = n.begin(); it != n.end(); ++it) o[it->first.Scalar()] = yaml_to_json(it->second);
    return o;
  }
  if (n.IsSequence()) {
    J a = J::array();
    for (std::size_t k = 0; k < n.size(); ++k) a.push_back(yaml_to_json(n[k]));
    return a;
  }
  if (!n.IsDefined() || n.IsNull()) return nullptr;
  const std::string& s = n.Scalar();
  if (s == "true" || s == "false") return s == "true";
  if (n.Tag() != "!") {  // "!": a quoted scalar, a string whatever it reads like
    long long i;
    if (s.find_first_of(".eE") == std::string::npos && YAML::convert<long long>::decode(n, i)) return i;
    double d;
    if (YAML::convert<double>::decode(n, d) && std::isfinite(d)) return d;  // .inf stays text, as it was written
  }
  return s;
}

}  // namespace fracdem
