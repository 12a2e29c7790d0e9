// Frames of a session and their bit-for-bit comparisons (fracdem/testing/frame.hpp).
#include "fracdem/testing/frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fracdem/session.hpp"

namespace fracdem::testing {

namespace fs = std::filesystem;

const Column* Frame::find(const std::string& n) const {
  for (const auto& c : columns)
    if (c.name == n) return &c;
  return nullptr;
}

std::string format_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

namespace {

template <class T>
std::vector<double> as_doubles(const std::vector<T>& v) {
  return std::vector<double>(v.begin(), v.end());
}

// The same bits (so +0 and -0 differ, as a later division would tell), or both NaN.
bool same(double x, double y) {
  if (std::isnan(x) && std::isnan(y)) return true;
  return std::memcmp(&x, &y, sizeof x) == 0;
}

}  // namespace

Frame snapshot(const Session& s, const std::string& name) {
  const World& w = s.world();
  Frame f{name, {}};
  f.add("step", static_cast<double>(w.step));
  f.add("time", w.time);
  f.add("dt", w.dt);
  for (const auto& col : s.particle_column_names()) {
    const auto v = s.particle_column(col);
    f.add("particles." + col, std::vector<double>(v.begin(), v.end()));
  }
  for (std::size_t t = 0; t < w.bonds.size(); ++t) {
    const BondTable& T = w.bonds[t];
    const std::string pre = "bonds" + std::to_string(t) + "." + T.law + ".";
    f.add(pre + "broken", as_doubles(T.broken));
    for (auto [n, col] : {std::pair{"rest_length", &T.rest_length}, std::pair{"strain", &T.strain},
                          std::pair{"axial_force", &T.axial_force}, std::pair{"fxi", &T.fxi},
                          std::pair{"fyi", &T.fyi}, std::pair{"phi_i", &T.phi_i}, std::pair{"phi_j", &T.phi_j},
                          std::pair{"ti", &T.ti}, std::pair{"tj", &T.tj}, std::pair{"shear_force", &T.shear_force},
                          std::pair{"energy", &T.energy}})
      if (!col->empty()) f.add(pre + n, *col);
  }
  const ContactTable& C = w.contacts;
  f.add("contacts.i", as_doubles(C.i));
  f.add("contacts.j", as_doubles(C.j));
  for (auto [n, col] : {std::pair{"overlap", &C.overlap}, std::pair{"normal_force", &C.normal_force},
                        std::pair{"fxi", &C.fxi}, std::pair{"fyi", &C.fyi}, std::pair{"ti", &C.ti},
                        std::pair{"tj", &C.tj}, std::pair{"slip", &C.slip}})
    if (!col->empty()) f.add("contacts." + std::string(n), *col);
  std::vector<double> bstep, btime, bel, btab, bbond, bx, by, bcause;
  for (const auto& e : w.breaks) {
    bstep.push_back(static_cast<double>(e.step)), btime.push_back(e.time);
    bel.push_back(static_cast<double>(e.element)), btab.push_back(e.table), bbond.push_back(e.bond);
    bx.push_back(e.x), by.push_back(e.y), bcause.push_back(static_cast<double>(e.cause));
  }
  f.add("breaks.step", bstep);
  f.add("breaks.time", btime);
  f.add("breaks.element", bel);
  f.add("breaks.table", btab);
  f.add("breaks.bond", bbond);
  f.add("breaks.x", bx);
  f.add("breaks.y", by);
  f.add("breaks.cause", bcause);
  const Observables o = s.observables();
  for (std::size_t k = 0; k < o.names.size(); ++k) f.add("obs." + o.names[k], o.values[k]);
  return f;
}

std::vector<std::string> differences(const std::vector<Frame>& a, const std::vector<Frame>& b, const std::string& what,
                                     int limit) {
  std::vector<std::string> out;
  if (a.size() != b.size()) {
    out.push_back(what + ": " + std::to_string(a.size()) + " frames against " + std::to_string(b.size()));
    return out;
  }
  for (std::size_t f = 0; f < a.size(); ++f) {
    const Frame &fa = a[f], &fb = b[f];
    const std::string at = what + ": " + fa.name;
    for (const auto& ca : fa.columns) {
      const Column* cb = fb.find(ca.name);
      if (!cb) {
        out.push_back(at + ": column '" + ca.name + "' only on the first side");
        continue;
      }
      if (ca.values.size() != cb->values.size()) {
        out.push_back(at + "." + ca.name + ": " + std::to_string(ca.values.size()) + " values against " +
                      std::to_string(cb->values.size()));
        continue;
      }
      int reported = 0;
      std::size_t differing = 0;
      for (std::size_t i = 0; i < ca.values.size(); ++i) {
        const double x = ca.values[i], y = cb->values[i];
        if (same(x, y)) continue;
        ++differing;
        if (reported++ < limit)
          out.push_back(at + "." + ca.name + "[" + std::to_string(i) + "] = " + format_number(x) + " against " +
                        format_number(y));
      }
      if (reported > limit)
        out.push_back(at + "." + ca.name + ": " + std::to_string(differing) + " of " + std::to_string(ca.values.size()) +
                      " values differ");
    }
    for (const auto& cb : fb.columns)
      if (!fa.find(cb.name)) out.push_back(at + ": column '" + cb.name + "' only on the second side");
  }
  return out;
}

namespace {

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Regular files under `root`, relative, without run.json, run.log (wall times,
// paths, the command line) and checkpoints/.
std::set<std::string> files_under(const fs::path& root) {
  std::set<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return out;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), root);
    if (it->is_directory() && rel == "checkpoints") {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && rel != "run.json" && rel != "run.log") out.insert(rel.string());
  }
  return out;
}

}  // namespace

std::vector<std::string> folder_differences(const std::string& a, const std::string& b, const std::string& what) {
  std::vector<std::string> out;
  const auto fa = files_under(a), fb = files_under(b);
  for (const auto& f : fa) {
    if (!fb.count(f)) {
      out.push_back(what + ": " + f + " is written only by the first run");
      continue;
    }
    const std::string x = bytes_of(fs::path(a) / f), y = bytes_of(fs::path(b) / f);
    if (x == y) continue;
    std::size_t at = 0;
    while (at < x.size() && at < y.size() && x[at] == y[at]) ++at;
    std::size_t line = 1;
    for (std::size_t k = 0; k < at; ++k) line += x[k] == '\n';
    out.push_back(what + ": " + f + " differs from byte " + std::to_string(at) + " (line " + std::to_string(line) +
                  "; " + std::to_string(x.size()) + " bytes against " + std::to_string(y.size()) + ")");
  }
  for (const auto& f : fb)
    if (!fa.count(f)) out.push_back(what + ": " + f + " is written only by the second run");
  return out;
}

}  // namespace fracdem::testing
