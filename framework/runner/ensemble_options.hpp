#pragma once
// The options of `fracdem ensemble` (parsed with the rest of the command line in cli.cpp).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ensemble_sweep.hpp"

namespace fracdem::runner {

struct EnsembleOptions {
  std::string scene, out, key;
  long realizations = -1;
  std::optional<std::uint64_t> seed_base;
  std::vector<std::string> sets;
  std::map<long, std::vector<std::string>> realization_sets;  // --set-realization K:…
  std::vector<GridAxis> grid;  // --grid key=v1,v2,…: a sweep, one ensemble per point
  int threads = 1;
  int jobs = 0;  // 0: the cores over --threads (local), 1 per rank (MPI)
  bool plots = true, quiet = false;
};

}  // namespace fracdem::runner
