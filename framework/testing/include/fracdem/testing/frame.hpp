#pragma once
// What the test kit compares: a frame is named columns of numbers recorded
// from a session (forces, positions, per-bond results, observables, the
// numbers of output files). Two frames are compared bit for bit
// (differences()) or, against a reference case, within a tolerance
// (fracdem/testing/reference.hpp). No GoogleTest here: the comparisons return
// their findings as text, fracdem/testing.hpp turns them into test failures.

#include <string>
#include <vector>

namespace fracdem {
class Session;
}

namespace fracdem::testing {

struct Column {
  std::string name;
  std::vector<double> values;
};

// One recorded moment ("step0", "after", "built", "files", "state").
struct Frame {
  std::string name;
  std::vector<Column> columns;
  void add(const std::string& n, std::vector<double> v) { columns.push_back({n, std::move(v)}); }
  void add(const std::string& n, double v) { columns.push_back({n, {v}}); }
  const Column* find(const std::string& n) const;
};

// Everything a session holds that a step can change, for bit-for-bit
// comparisons: step, time, dt; every particle column; every column of every
// bond table; every candidate contact pair and its slots; every break with its
// step, time, place and cause; every observable (kernel, loadings, walls,
// analyses). The reference frames (reference.hpp) record a fixed subset.
Frame snapshot(const Session& s, const std::string& name = "state");

// Every difference between two lists of frames, bit for bit (a NaN equals a
// NaN), each line naming `what`, the frame, the column and the index; at most
// `limit` lines per column. Empty: identical.
std::vector<std::string> differences(const std::vector<Frame>& a, const std::vector<Frame>& b,
                                     const std::string& what, int limit = 5);

// Every file of folder `b` that differs from, or is missing in, folder `a`, and
// the other way round, compared byte for byte; run.json (wall times, paths)
// and checkpoints/ are left out. Empty: identical.
std::vector<std::string> folder_differences(const std::string& a, const std::string& b, const std::string& what);

// A number with every digit (%.17g), .nan, .inf, -.inf.
std::string format_number(double v);

}  // namespace fracdem::testing
