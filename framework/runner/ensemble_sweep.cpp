#include "ensemble_sweep.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "fracdem/atomic_file.hpp"

namespace fs = std::filesystem;

namespace fracdem::runner {

namespace {

// The fields of one CSV line, quotes kept as written (the tables here are the
// ensemble's own: a quoted field has no newline in it).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(fields(line));
  return rows;
}

std::string quoted(const std::string& v) {
  if (v.find_first_of(",\"") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

bool parse_grid_axis(const std::string& text, GridAxis& axis, std::string& err) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    err = "--grid expects key.path=v1,v2,... (at least one value), found '" + text + "'";
    return false;
  }
  axis.key = text.substr(0, eq);
  axis.values.assign(1, "");
  int depth = 0;
  for (char c : text.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) axis.values.emplace_back();
    else axis.values.back() += c;
  }
  for (const auto& v : axis.values)
    if (v.empty()) {
      err = "--grid " + axis.key + ": an empty value in '" + text.substr(eq + 1) + "'";
      return false;
    }
  return true;
}

std::vector<GridPoint> grid_points(const std::vector<GridAxis>& axes) {
  std::vector<GridPoint> points(1);
  for (const auto& a : axes) {
    std::vector<GridPoint> next;
    for (const auto& p : points)
      for (const auto& v : a.values) {
        GridPoint q = p;
        q.values.push_back(v);
        q.sets.push_back(a.key + "=" + v);
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "point_%04zu", k);
    points[k].index = static_cast<long>(k);
    points[k].folder = name;
  }
  return points;
}

void write_sweep_tables(const fs::path& out, const std::vector<GridAxis>& axes, const std::vector<GridPoint>& points) {
  std::ostringstream pts;
  pts << "point,folder";
  for (const auto& a : axes) pts << ',' << quoted(a.key);
  pts << '\n';
  for (const auto& p : points) {
    pts << p.index << ',' << p.folder;
    for (const auto& v : p.values) pts << ',' << quoted(v);
    pts << '\n';
  }
  write_file_atomic((out / "points.csv").string(), pts.str());

  // The header of the first point that has each table sets the columns: every
  // point runs the same scene with other values, so they have the same columns.
  std::vector<std::string> run_cols, summary_cols;
  for (const auto& p : points) {
    const auto runs = read_csv(out / p.folder / "realizations.csv");
    const auto summary = read_csv(out / p.folder / "aggregate" / "per_realization.csv");
    if (run_cols.empty() && !runs.empty()) run_cols = runs.front();
    if (summary_cols.empty() && !summary.empty()) summary_cols = summary.front();
  }
  std::ostringstream csv;
  csv << "point";
  for (const auto& a : axes) csv << ',' << quoted(a.key);
  for (const auto& c : run_cols) csv << ',' << c;
  for (std::size_t k = 2; k < summary_cols.size(); ++k) csv << ',' << summary_cols[k];  // after realization, seed
  csv << '\n';
  for (const auto& p : points) {
    const auto runs = read_csv(out / p.folder / "realizations.csv");
    std::map<std::string, std::vector<std::string>> summary;  // by realisation index
    const auto rows = read_csv(out / p.folder / "aggregate" / "per_realization.csv");
    for (std::size_t r = 1; r < rows.size(); ++r) summary[rows[r].front()] = rows[r];
    for (std::size_t r = 1; r < runs.size(); ++r) {
      csv << p.index;
      for (const auto& v : p.values) csv << ',' << quoted(v);
      for (std::size_t c = 0; c < run_cols.size(); ++c) {
        std::string v = c < runs[r].size() ? runs[r][c] : "";
        if (c < run_cols.size() && run_cols[c] == "folder" && !v.empty()) v = p.folder + "/" + v;
        csv << ',' << v;
      }
      const auto it = summary.find(runs[r].front());
      for (std::size_t k = 2; k < summary_cols.size(); ++k)
        csv << ',' << (it != summary.end() && k < it->second.size() ? it->second[k] : "");
      csv << '\n';
    }
  }
  write_file_atomic((out / "sweep.csv").string(), csv.str());
}

}  // namespace fracdem::runner
