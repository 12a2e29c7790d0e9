// Reading, comparing and (re)writing reference cases (fracdem/testing/reference.hpp).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fracdem/catalog.hpp"
#include "fracdem/families.hpp"
#include "fracdem/testing/reference.hpp"

namespace fracdem::testing {

namespace fs = std::filesystem;

std::vector<std::string> case_files(const std::string& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return out;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == ".yaml") out.push_back(it->path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string case_test_name(const std::string& path) {
  std::string n = fs::path(path).stem().string();
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

namespace {

std::string read_text(const std::string& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The hand-written part: everything above the marker line.
std::string head_of(const std::string& text) {
  const auto at = text.find(kReferenceMarker);
  std::string head = at == std::string::npos ? text : text.substr(0, at);
  while (!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
  return head + "\n";
}

// The family of a plugin that is on the search path, or "".
std::string family_of_plugin(const std::string& plugin) {
  for (const auto& p : catalog::list_plugins().plugins)
    if (p.name == plugin) return p.family;
  return "";
}

ReplayKind kind_of(const std::string& family, const std::string& path) {
  const FamilyInfo* f = find_family(family);
  if (!f) throw std::runtime_error(path + ": no family '" + family + "' in the family table");
  switch (f->produces) {
    case Produces::model: return ReplayKind::generator;
    case Produces::files: return ReplayKind::output;
    case Produces::dynamics: break;
  }
  return ReplayKind::dynamics;
}

}  // namespace

Case load_case(const std::string& path) {
  Case c;
  c.path = path;
  c.name = fs::path(path).stem().string();
  const std::string text = read_text(path);
  c.head = head_of(text);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  auto need = [&](const char* key) {
    if (!root[key]) throw std::runtime_error(path + ": no '" + key + "'");
    return root[key];
  };
  try {
    c.plugin = need("plugin").as<std::string>();
    c.scene = need("scene").as<std::string>();
    c.steps = root["steps"] ? root["steps"].as<int>() : 0;
    c.tolerance = need("tolerance").as<double>();
    if (const auto p = root["perturb"]) {
      if (p["seed"]) c.perturb.seed = p["seed"].as<unsigned long long>();
      if (p["position"]) c.perturb.position = p["position"].as<double>();
      if (p["rotation"]) c.perturb.rotation = p["rotation"].as<double>();
      if (p["velocity"]) c.perturb.velocity = p["velocity"].as<double>();
      if (p["angular_velocity"]) c.perturb.angular_velocity = p["angular_velocity"].as<double>();
    }
    if (const auto r = root["reference"])
      for (const auto& f : r) {
        Frame frame{f.first.as<std::string>(), {}};
        for (const auto& col : f.second)
          frame.add(col.first.as<std::string>(), col.second.as<std::vector<double>>());
        c.reference.push_back(std::move(frame));
      }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  // The folder names the family (tests/reference/<family>/); elsewhere the plugin does.
  const std::string folder = fs::path(path).parent_path().filename().string();
  c.family = find_family(folder) ? folder : family_of_plugin(c.plugin);
  if (c.family.empty())
    throw std::runtime_error(path + ": plugin '" + c.plugin +
                             "' is not on the plugin search path (FRACDEM_PLUGIN_PATH), and the case's folder '" +
                             folder + "' is not a family name either");
  c.kind = kind_of(c.family, path);
  return c;
}

bool generate_mode() {
  const char* g = std::getenv("FRACDEM_REFERENCE_GENERATE");
  return g && *g && std::string(g) != "0";
}

void write_reference(const Case& c, const std::vector<Frame>& frames) {
  std::ostringstream os;
  os << c.head << kReferenceMarker << "\nreference:\n";
  for (const auto& f : frames) {
    os << "  " << f.name << ":\n";
    for (const auto& col : f.columns) {
      std::string line = "    \"" + col.name + "\": [";
      for (std::size_t k = 0; k < col.values.size(); ++k) {
        std::string v = format_number(col.values[k]);
        if (k + 1 < col.values.size()) v += ", ";
        if (line.size() + v.size() > 110) {  // wrap long lists: diffs stay readable
          os << line << "\n";
          line = "      ";
        }
        line += v;
      }
      os << line << "]\n";
    }
  }
  const std::string tmp = c.path + ".tmp";
  {
    std::ofstream out(tmp);
    out << os.str();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, c.path);
}

std::vector<std::string> reference_differences(const Case& c, const std::vector<Frame>& got) {
  std::vector<std::string> out;
  if (c.reference.empty())
    return {c.path + " has no reference frames: run the test with FRACDEM_REFERENCE_GENERATE=1 "
                     "(in a fracdem checkout: scripts/reference-generate " + c.name + ")"};
  for (const auto& ref : c.reference) {
    const Frame* g = nullptr;
    for (const auto& f : got)
      if (f.name == ref.name) g = &f;
    if (!g) {
      out.push_back(c.name + ": the replay has no frame '" + ref.name + "'");
      continue;
    }
    for (const auto& rc : ref.columns) {
      const Column* gc = g->find(rc.name);
      if (!gc) {
        out.push_back(c.name + " " + ref.name + ": the replay has no column '" + rc.name + "'");
        continue;
      }
      if (gc->values.size() != rc.values.size()) {
        out.push_back(c.name + " " + ref.name + "." + rc.name + ": " + std::to_string(gc->values.size()) +
                      " values, the reference has " + std::to_string(rc.values.size()));
        continue;
      }
      double scale = 0;
      for (double v : rc.values)
        if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
      // Relative to the column's largest value: a force near zero in a column of
      // large forces is compared at the precision the large ones have.
      const double tol = c.tolerance * (scale > 0 ? scale : 1.0);
      int reported = 0;
      for (std::size_t k = 0; k < rc.values.size(); ++k) {
        const double e = rc.values[k], a = gc->values[k];
        const bool ok = std::isnan(e) ? std::isnan(a) : (std::isinf(e) ? a == e : std::abs(a - e) <= tol);
        if (!ok && reported++ < 5) {
          std::ostringstream m;
          m << c.name << " " << ref.name << "." << rc.name << "[" << k << "] = " << format_number(a)
            << ", the reference has " << format_number(e) << " (difference " << std::abs(a - e) << ", allowed " << tol
            << ")";
          out.push_back(m.str());
        }
      }
    }
    for (const auto& gc : g->columns)
      if (!ref.find(gc.name))
        out.push_back(c.name + " " + ref.name + ": column '" + gc.name +
                      "' is not in the reference: regenerate it (FRACDEM_REFERENCE_GENERATE=1)");
  }
  return out;
}

std::vector<std::string> check_case(const Case& c) {
  std::vector<std::string> out;
  // The case must exercise the plugin it is about.
  if (c.scene.find("type: " + c.plugin) == std::string::npos)
    return {c.path + ": the scene does not use '" + c.plugin + "'"};
  try {
    const auto plain = replay(c, 1);
    if (generate_mode()) {
      write_reference(c, plain);
      std::printf("wrote the reference of %s\n", c.path.c_str());
    } else {
      out = reference_differences(c, plain);
    }
    const auto two = differences(plain, replay(c, 2), c.name + ": one thread against two");
    out.insert(out.end(), two.begin(), two.end());
    // After a checkpoint: the dynamics families, whose state evolves.
    if (c.kind == ReplayKind::dynamics && c.steps >= 2) {
      const auto d = differences({plain.back()}, replay_dynamics_restarted(c),
                                 c.name + ": plain against restarted from a checkpoint at step " +
                                     std::to_string(c.steps / 2));
      out.insert(out.end(), d.begin(), d.end());
    }
  } catch (const std::exception& e) {
    out.push_back(c.path + ": the replay failed: " + e.what());
  }
  return out;
}

std::vector<std::string> check_case(const std::string& path) {
  try {
    return check_case(load_case(path));
  } catch (const std::exception& e) {
    return {e.what()};
  }
}

}  // namespace fracdem::testing
