// --set key.path=value: an override applied to the scene tree before it is
// validated, with the canonical path it reached (for locating its errors).

#include "scene.hpp"

namespace fracdem {

namespace {

// "bonds.0.E", "bonds[0].E" -> segments {bonds, [0], E}
std::vector<std::string> split_path(const std::string& p) {
  std::vector<std::string> segs;
  std::string cur;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const char c = p[k];
    if (c == '.' || c == '[' || c == ']') {
      if (!cur.empty()) segs.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) segs.push_back(cur);
  return segs;
}

bool is_index(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

}  // namespace

// Applies one --set; returns "" or a message.
std::string apply_override(YAML::Node& root, const std::string& text, Override& out) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return "expected key.path=value, found '" + text + "'";
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  auto segs = split_path(key);
  if (segs.empty()) return "expected key.path=value, found '" + text + "'";
  YAML::Node val;
  try {
    val = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    return "the value '" + value + "' is not valid YAML: " + e.msg;
  }
  std::string canon;
  YAML::Node cur = root;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const bool last = k + 1 == segs.size();
    const std::string& s = segs[k];
    if (cur.IsSequence()) {
      if (!is_index(s)) return "'" + canon + "' is a list: expected an index, found '" + s + "'";
      const std::size_t idx = std::stoul(s);
      if (idx >= cur.size())
        return "'" + canon + "' has " + std::to_string(cur.size()) + (cur.size() == 1 ? " entry" : " entries") + ", no index " + s;
      canon += "[" + s + "]";
      if (last) { cur[idx] = val; break; }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else {
      if (cur.IsDefined() && !cur.IsNull() && !cur.IsMap())
        return "'" + canon + "' is a single value, it has no key '" + s + "'";
      canon += (canon.empty() ? "" : ".") + s;
      if (last) { cur[s] = val; break; }
      YAML::Node next = cur[s];
      cur.reset(next);
    }
  }
  out.text = text;
  out.path = canon;
  return "";
}

}  // namespace fracdem
