#include "json.hpp"

#include <cmath>
#include <cstdio>

namespace fracdem {

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += static_cast<char>(c);
        }
    }
  }
  return o + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string yaml_to_json(const YAML::Node& n, int indent) {
  const std::string pad(indent + 2, ' '), end(indent, ' ');
  if (n.IsMap()) {
    if (n.size() == 0) return "{}";
    std::string o = "{\n";
    bool first = true;
    for (auto it = n.begin(); it != n.end(); ++it) {
      o += (first ? "" : ",\n") + pad + json_string(it->first.Scalar()) + ": " + yaml_to_json(it->second, indent + 2);
      first = false;
    }
    return o + "\n" + end + "}";
  }
  if (n.IsSequence()) {
    if (n.size() == 0) return "[]";
    std::string o = "[";
    for (std::size_t k = 0; k < n.size(); ++k) o += (k ? ", " : "") + yaml_to_json(n[k], indent + 2);
    return o + "]";
  }
  if (!n.IsDefined() || n.IsNull()) return "null";
  const std::string& s = n.Scalar();
  if (s == "true" || s == "false") return s;
  double d;
  if (n.Tag() != "!" && YAML::convert<double>::decode(n, d) && std::isfinite(d)) return json_number(d);
  return json_string(s);
}

}  // namespace fracdem
