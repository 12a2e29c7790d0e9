#pragma once
// Statistics over the realisations of an ensemble (docs/user-guide.md
// "Ensembles"): the observables.csv of every finished realisation, matched row
// by row on a key column, reduced to mean, standard deviation and percentiles.
// Everything runs in realisation order with fixed formatting, so the files are
// the same byte for byte however the realisations were scheduled (one process,
// local jobs or MPI ranks).

#include <cstdint>
#include <string>
#include <vector>

namespace fracdem::runner {

struct RealizationData {
  int index = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> names;         // the header of observables.csv
  std::vector<std::vector<double>> rows;  // its rows, every one of names.size() numbers
};

// Reads a realisation's observables.csv; throws std::runtime_error naming the
// file and line of anything that is not a header and rows of numbers.
RealizationData read_observables(const std::string& file);

// Sample statistics of one column at one key: the order statistics give the
// percentiles by linear interpolation (numpy's default, Hyndman and Fan type 7).
struct Stats {
  std::size_t n = 0;
  double mean = 0, std = 0, p05 = 0, p50 = 0, p95 = 0, min = 0, max = 0;
};
Stats stats_of(std::vector<double> values);

struct AggregateSummary {
  std::string key;               // the column rows are matched on
  std::size_t keys = 0;          // rows of aggregate/observables.csv
  std::size_t realizations = 0;  // realisations aggregated
  std::vector<std::string> warnings;
};

// Writes into `dir`:
//   observables.csv     key, n, then <name>_mean, _std, _p05, _p50, _p95 of each
//                       other column, one row per key value any realisation reached
//   extremes.csv        per observable: the final value and the peak (largest
//                       value) of each realisation, as mean, std, min, max
//   per_realization.csv realization, seed, <name>_final and <name>_peak: the
//                       distribution itself (strengths for a Weibull plot)
// The key is `key` if given, else load_step (quasi-static runs) or step.
// Realisations whose header differs from the first one's are left out with a warning.
AggregateSummary write_aggregate(const std::vector<RealizationData>& runs, const std::string& dir,
                                 const std::string& key = "");

}  // namespace fracdem::runner
