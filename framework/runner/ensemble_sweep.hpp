#pragma once
// A parameter sweep of `fracdem ensemble --grid key=v1,v2,...`: the grid's
// points (the product of every --grid, the last varying fastest), each an
// ensemble of its own in OUT/point_NNNN/, and the table of every run of the
// sweep (OUT/sweep.csv) with the point's parameters and each run's summary.

#include <filesystem>
#include <string>
#include <vector>

namespace fracdem::runner {

struct GridAxis {
  std::string key;                  // a --set key path, e.g. bonds[0].k
  std::vector<std::string> values;  // as given (YAML text)
};

struct GridPoint {
  long index = 0;
  std::string folder;               // point_0000
  std::vector<std::string> values;  // one per axis
  std::vector<std::string> sets;    // key=value, one per axis
};

// "key=v1,v2,v3" (values split at commas outside [] and {}, so a list value
// stays whole); false with `err` on a malformed one.
bool parse_grid_axis(const std::string& text, GridAxis& axis, std::string& err);

std::vector<GridPoint> grid_points(const std::vector<GridAxis>& axes);

// OUT/points.csv (point, folder, one column per axis) and OUT/sweep.csv: one
// row per run (point, the axes' values, then the point's realizations.csv row
// and its summary from aggregate/per_realization.csv), from what the points'
// folders hold now.
void write_sweep_tables(const std::filesystem::path& out, const std::vector<GridAxis>& axes,
                        const std::vector<GridPoint>& points);

}  // namespace fracdem::runner
