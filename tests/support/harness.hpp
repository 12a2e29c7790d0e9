#pragma once
// Builds a Simulation from scene text for tests: the same loader, validation
// and plugin libraries a user's run goes through.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>

#include <memory>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

#include "scene.hpp"
#include "simulation.hpp"

namespace fracdem::test {

struct Built {
  std::unique_ptr<PluginCatalog> catalog;
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulation> sim;
  World& world() { return sim->world(); }
};

inline Built build(const std::string& text, const SceneOptions& opts = {}) {
  Built b;
  b.catalog = std::make_unique<PluginCatalog>();
  Diagnostics diag;
  b.scene = std::make_unique<Scene>(load_scene_text(text, "test-scene", opts, *b.catalog, diag));
  if (!diag.empty()) throw std::runtime_error("scene does not validate:\n" + diag.format() + "\n" + text);
  b.sim = std::make_unique<Simulation>(*b.scene, *b.catalog);
  return b;
}

// The message of the error that building the scene raises; "" if it builds.
inline std::string build_error(const std::string& text) {
  try {
    build(text);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A triangular lattice scene with central springs; the caller adds the rest.
inline std::string lattice(int nx, int ny, double k = 1.0, double density = 1.9245) {
  return "fracdem: 1\nseed: 7\n"
         "model: {type: triangular_lattice, nx: " + std::to_string(nx) + ", ny: " + std::to_string(ny) +
         ", spacing: 1.0, fibre_fraction: 0.6, density: " + std::to_string(density) + "}\n"
         "bonds: [{type: central_spring, k: " + std::to_string(k) + "}]\n";
}

inline std::string run_command(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) { status = -1; return out; }
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

// A number as scene text, every digit kept (std::to_string keeps six decimals).
inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// Least-squares slope of u against x: the strain of a displacement field.
inline double slope(const std::vector<double>& x, const std::vector<double>& u) {
  double sx = 0, su = 0, sxx = 0, sxu = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], su += u[k], sxx += x[k] * x[k], sxu += x[k] * u[k];
  return (n * sxu - sx * su) / (n * sxx - sx * sx);
}

// Runs a built scene to its end without a progress line, writing into out_dir
// (emptied first; nothing written when empty).
inline RunResult run_quiet(Built& b, const std::string& out_dir = "") {
  if (!out_dir.empty()) std::filesystem::remove_all(out_dir);
  RunOptions ro;
  ro.out_dir = out_dir;
  ro.quiet = true;
  return b.sim->run(ro);
}

// A CSV file with a header row, as columns by name (every value a number).
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  const std::vector<double>& operator[](const std::string& n) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return cols.at(k);
    throw std::runtime_error("no column '" + n + "'");
  }
  std::size_t size() const { return rows.size(); }
  std::vector<std::vector<double>> cols;
};
inline Table read_csv(const std::string& path) {
  Table t;
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string line;
  auto next = [&] {
    line.clear();
    int c;
    while ((c = std::fgetc(f)) != EOF && c != '\n') line += static_cast<char>(c);
    return !(line.empty() && c == EOF);
  };
  auto split = [](const std::string& l) {
    std::vector<std::string> out(1);
    for (char ch : l) {
      if (ch == ',') out.emplace_back();
      else out.back().push_back(ch);
    }
    return out;
  };
  if (next()) t.names = split(line);
  t.cols.assign(t.names.size(), {});
  while (next()) {
    if (line.empty()) continue;
    std::vector<double> row;
    for (auto& v : split(line)) row.push_back(std::stod(v));
    for (std::size_t k = 0; k < row.size() && k < t.cols.size(); ++k) t.cols[k].push_back(row[k]);
    t.rows.push_back(std::move(row));
  }
  std::fclose(f);
  return t;
}

// The text of a file of the source tree, e.g. "scenes/transverse_ply_small.yaml".
inline std::string source_file(const std::string& rel) {
  std::FILE* f = std::fopen((std::string(FRACDEM_SOURCE_DIR) + "/" + rel).c_str(), "r");
  if (!f) throw std::runtime_error("cannot read " + rel);
  std::string s;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  std::fclose(f);
  return s;
}

inline std::string fracdem_binary() { return std::string(FRACDEM_BINARY_DIR) + "/bin/fracdem"; }

// A whole file as bytes ("" if it cannot be read).
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Starts args[0] with the arguments args[1..] in the background, stdout and
// stderr to /dev/null (tests that signal or kill it wait for it themselves).
// Returns the pid, or -1.
inline pid_t spawn_silent(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}
inline std::string source_dir() { return FRACDEM_SOURCE_DIR; }

}  // namespace fracdem::test
