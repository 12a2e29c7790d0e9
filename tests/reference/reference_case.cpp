// Reading, comparing and (re)writing the reference cases of tests/reference/.
#include "reference_case.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fracdem::reference {

namespace fs = std::filesystem;

const Column* Frame::find(const std::string& n) const {
  for (const auto& c : columns)
    if (c.name == n) return &c;
  return nullptr;
}

fs::path reference_dir() { return fs::path(FRACDEM_SOURCE_DIR) / "tests" / "reference"; }

std::vector<fs::path> case_files(const std::string& family) {
  std::vector<fs::path> out;
  const fs::path dir = reference_dir() / family;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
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

std::string format_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

Case load_case(const fs::path& path) {
  Case c;
  c.path = path;
  c.family = path.parent_path().filename().string();
  c.name = path.stem().string();
  const std::string text = read_text(path);
  c.head = head_of(text);
  const YAML::Node root = YAML::Load(text);
  auto need = [&](const char* key) {
    if (!root[key]) throw std::runtime_error(path.string() + ": no '" + key + "'");
    return root[key];
  };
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
      for (const auto& col : f.second) frame.add(col.first.as<std::string>(), col.second.as<std::vector<double>>());
      c.reference.push_back(std::move(frame));
    }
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
  const fs::path tmp = c.path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << os.str();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, c.path);
}

void expect_matches_reference(const Case& c, const std::vector<Frame>& got) {
  ASSERT_FALSE(c.reference.empty()) << c.path.string()
                                    << " has no reference frames: run scripts/reference-generate " << c.name;
  for (const auto& ref : c.reference) {
    const Frame* g = nullptr;
    for (const auto& f : got)
      if (f.name == ref.name) g = &f;
    if (!g) {
      ADD_FAILURE() << c.name << ": the replay has no frame '" << ref.name << "'";
      continue;
    }
    for (const auto& rc : ref.columns) {
      const Column* gc = g->find(rc.name);
      if (!gc) {
        ADD_FAILURE() << c.name << " " << ref.name << ": the replay has no column '" << rc.name << "'";
        continue;
      }
      if (gc->values.size() != rc.values.size()) {
        ADD_FAILURE() << c.name << " " << ref.name << "." << rc.name << ": " << gc->values.size()
                      << " values, the reference has " << rc.values.size();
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
        if (!ok && reported++ < 5)
          ADD_FAILURE() << c.name << " " << ref.name << "." << rc.name << "[" << k << "] = " << format_number(a)
                        << ", the reference has " << format_number(e) << " (difference " << std::abs(a - e)
                        << ", allowed " << tol << ")";
      }
    }
    for (const auto& gc : g->columns)
      if (!ref.find(gc.name))
        ADD_FAILURE() << c.name << " " << ref.name << ": column '" << gc.name
                      << "' is not in the reference: run scripts/reference-generate " << c.name;
  }
}

void expect_identical(const std::vector<Frame>& a, const std::vector<Frame>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t f = 0; f < a.size(); ++f) {
    ASSERT_EQ(a[f].columns.size(), b[f].columns.size()) << what << " frame " << a[f].name;
    for (std::size_t k = 0; k < a[f].columns.size(); ++k) {
      const auto& ca = a[f].columns[k];
      const auto& cb = b[f].columns[k];
      ASSERT_EQ(ca.name, cb.name) << what;
      ASSERT_EQ(ca.values.size(), cb.values.size()) << what << " " << a[f].name << "." << ca.name;
      int reported = 0;
      for (std::size_t i = 0; i < ca.values.size(); ++i) {
        const double x = ca.values[i], y = cb.values[i];
        const bool same = (std::isnan(x) && std::isnan(y)) || x == y;
        if (!same && reported++ < 5)
          ADD_FAILURE() << what << ": " << a[f].name << "." << ca.name << "[" << i << "] = " << format_number(x)
                        << " against " << format_number(y);
      }
    }
  }
}

void check_or_generate(const Case& c, const std::vector<Frame>& got) {
  if (generate_mode()) {
    write_reference(c, got);
    std::printf("wrote the reference of %s\n", c.path.string().c_str());
    return;
  }
  expect_matches_reference(c, got);
}

}  // namespace fracdem::reference
