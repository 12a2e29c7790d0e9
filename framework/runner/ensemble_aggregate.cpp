#include "ensemble_aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fracdem::runner {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// %.12g: the precision of the observables.csv the numbers come from.
std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o << text;
    if (!o) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace

RealizationData read_observables(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read");
  RealizationData d;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw std::runtime_error(file + ": empty, no header");
  d.names = split(line);
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != d.names.size())
      throw std::runtime_error(file + ":" + std::to_string(ln) + ": " + std::to_string(cells.size()) +
                               " values, the header has " + std::to_string(d.names.size()));
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      row[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end)
        throw std::runtime_error(file + ":" + std::to_string(ln) + ": column " + d.names[c] + ": '" + cells[c] +
                                 "' is not a number");
    }
    d.rows.push_back(std::move(row));
  }
  return d;
}

Stats stats_of(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;  // in realisation order: the same sum however they were run
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = s.n > 1 ? std::sqrt(ss / static_cast<double>(s.n - 1)) : 0.0;
  std::sort(v.begin(), v.end());
  auto pct = [&](double q) {
    const double h = q * static_cast<double>(s.n - 1);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, s.n - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  s.p05 = pct(0.05), s.p50 = pct(0.5), s.p95 = pct(0.95);
  s.min = v.front(), s.max = v.back();
  return s;
}

AggregateSummary write_aggregate(const std::vector<RealizationData>& all, const std::string& dir,
                                 const std::string& key_wanted) {
  AggregateSummary sum;
  std::filesystem::create_directories(dir);
  if (all.empty()) {
    sum.warnings.push_back("no finished realisation to aggregate");
    return sum;
  }
  const auto& names = all.front().names;
  std::vector<const RealizationData*> runs;
  for (const auto& r : all) {
    if (r.names == names) runs.push_back(&r);
    else sum.warnings.push_back("realization " + std::to_string(r.index) +
                                ": its observables.csv has other columns than realization " +
                                std::to_string(all.front().index) + "'s; left out");
  }
  auto column = [&](const std::string& n) -> long {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : it - names.begin();
  };
  sum.key = !key_wanted.empty() ? key_wanted : column("load_step") >= 0 ? "load_step" : "step";
  const long kc = column(sum.key);
  if (kc < 0) throw std::runtime_error("aggregate: observables.csv has no column '" + sum.key + "'");
  sum.realizations = runs.size();

  // Key value -> per realisation, the row holding it (the last one if a key repeats).
  std::map<double, std::vector<long>> rows_at;
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t i = 0; i < runs[r]->rows.size(); ++i) {
      auto& slot = rows_at[runs[r]->rows[i][kc]];
      slot.resize(runs.size(), -1);
      slot[r] = static_cast<long>(i);
    }

  std::ostringstream obs;
  obs << sum.key << ",n";
  for (std::size_t c = 0; c < names.size(); ++c)
    if (static_cast<long>(c) != kc)
      for (const char* s : {"_mean", "_std", "_p05", "_p50", "_p95"}) obs << ',' << names[c] << s;
  obs << '\n';
  std::vector<double> vals;
  for (const auto& [key, at] : rows_at) {
    std::size_t n = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) n += r < at.size() && at[r] >= 0;
    obs << fmt(key) << ',' << n;
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (static_cast<long>(c) == kc) continue;
      vals.clear();
      for (std::size_t r = 0; r < runs.size(); ++r)
        if (r < at.size() && at[r] >= 0) vals.push_back(runs[r]->rows[at[r]][c]);
      const Stats s = stats_of(vals);
      obs << ',' << fmt(s.mean) << ',' << fmt(s.std) << ',' << fmt(s.p05) << ',' << fmt(s.p50) << ',' << fmt(s.p95);
    }
    obs << '\n';
  }
  sum.keys = rows_at.size();
  write_text(std::filesystem::path(dir) / "observables.csv", obs.str());

  // The final row and the column maximum of every realisation.
  std::vector<std::vector<double>> final_of(names.size()), peak_of(names.size());
  std::ostringstream per;
  per << "realization,seed";
  for (const auto& n : names) per << ',' << n << "_final," << n << "_peak";
  per << '\n';
  for (const auto* r : runs) {
    per << r->index << ',' << r->seed;
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (r->rows.empty()) {
        per << ",,";
        continue;
      }
      double peak = r->rows.front()[c];
      for (const auto& row : r->rows) peak = std::max(peak, row[c]);
      final_of[c].push_back(r->rows.back()[c]);
      peak_of[c].push_back(peak);
      per << ',' << fmt(r->rows.back()[c]) << ',' << fmt(peak);
    }
    per << '\n';
  }
  write_text(std::filesystem::path(dir) / "per_realization.csv", per.str());

  std::ostringstream ext;
  ext << "observable,n,final_mean,final_std,final_min,final_max,peak_mean,peak_std,peak_min,peak_max\n";
  for (std::size_t c = 0; c < names.size(); ++c) {
    const Stats f = stats_of(final_of[c]), p = stats_of(peak_of[c]);
    ext << names[c] << ',' << f.n << ',' << fmt(f.mean) << ',' << fmt(f.std) << ',' << fmt(f.min) << ','
        << fmt(f.max) << ',' << fmt(p.mean) << ',' << fmt(p.std) << ',' << fmt(p.min) << ',' << fmt(p.max) << '\n';
  }
  write_text(std::filesystem::path(dir) / "extremes.csv", ext.str());
  return sum;
}

}  // namespace fracdem::runner
