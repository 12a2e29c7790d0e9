#pragma once
// The quasi-static test scene of test_fire and test_quasi_static_methods: a
// triangular lattice of central springs (k = 1, l0 = 1) pulled apart by its end
// columns, prescribed along x only, so the free particles find their own place
// in x and y; and a run of it that returns its observables.

#include <filesystem>
#include <string>
#include <unistd.h>

#include "harness.hpp"

namespace fracdem::test {

// `qs`: the quasi_static block; `more`: further top-level blocks (a fracture block).
inline std::string pulled_lattice(const std::string& qs, const std::string& more = "") {
  return lattice(20, 6) + more +
         "integrator: {type: velocity_verlet, dt: 0.25}\n"
         "loading:\n"
         "  - {type: velocity, group: {x_below: 0.75}, v: [-1.0, 0], dofs: x}\n"
         "  - {type: velocity, group: {x_above: 18.75}, v: [1.0, 0], dofs: x}\n"
         "damping: {type: viscous, gamma: 0.3}\n"
         "quasi_static: " + qs + "\n"
         "output: [{type: csv, every: 1}]\n"
         "stop: {}\n";
}

// Runs `b` to its end in a temporary folder named after `name`; its observables.csv.
inline Table run_observed(Built& b, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fracdem_pulled_" + name + "_" + std::to_string(::getpid()));
  const auto r = run_quiet(b, dir.string());
  EXPECT_EQ(r.status, RunStatus::Completed) << r.stop_reason;
  Table t = read_csv((dir / "observables.csv").string());
  fs::remove_all(dir);
  return t;
}

}  // namespace fracdem::test
