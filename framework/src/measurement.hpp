#pragma once
// What a run measures (VII observe of Wittel et al. Table 1): a registry of observable
// columns that the kernel's parts add to (clock, strain, stress, energies, the
// quasi-static driver's load step, the residual, the walls' forces), followed
// by the analyses' columns. The strain and stress come from a loading that
// imposes the strain, or from the two outermost loading groups along the axis.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "load_clock.hpp"
#include "plugin_set.hpp"

namespace fracdem {

class Measurement {
 public:
  // Finds how strain and stress are measured; a second loading imposing the
  // strain is a BuildError at its block.
  Measurement(const Scene& scene, const World& world, const PluginSet& plugins, const LoadClock& clock);

  // Adds a column (observation steps only: its value is computed on request).
  void add(std::string name, std::function<double()> value);
  // Every column's name in order, the analyses' included.
  std::vector<std::string> names() const;
  // The registry's columns, then each analysis's (which sees the kernel's).
  Observables observe() const;

  double strain() const;  // cheap: no analyses
  double stress() const;
  double load() const;    // stress times the section
  double kinetic_energy() const;
  // True when no path of intact bonds joins the lowest and highest loading groups.
  bool broken_in_two() const;

  // How the strain is measured, for the drivers and --dry-run.
  int strain_loading() const { return strain_loading_; }  // a loading imposing it, or -1
  int low_group() const { return lo_; }                   // outermost loading groups, or -1
  int high_group() const { return hi_; }
  int axis() const { return axis_; }
  double gauge_length() const { return gauge_length_; }
  const LoadClock& clock() const { return clock_; }
  const std::vector<std::vector<std::string>>& analysis_columns() const { return analysis_columns_; }
  // The columns of an analysis appended to PluginSet::analyses after construction.
  void add_analysis_columns(std::vector<std::string> columns) { analysis_columns_.push_back(std::move(columns)); }

 private:
  const World& world_;
  const PluginSet& plugins_;
  const LoadClock& clock_;
  std::vector<std::pair<std::string, std::function<double()>>> columns_;
  std::vector<std::vector<std::string>> analysis_columns_;
  mutable std::vector<double> analysis_values_;
  int strain_loading_ = -1, lo_ = -1, hi_ = -1, axis_ = 0;
  double gauge_length_ = 0;
  mutable std::vector<std::uint32_t> uf_parent_;  // scratch of broken_in_two()
  mutable std::vector<std::uint8_t> uf_mark_;
};

}  // namespace fracdem
