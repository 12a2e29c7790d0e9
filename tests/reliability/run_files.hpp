#pragma once
// Helpers of the reliability tests: run the fracdem binary on a scene of the
// repository shrunk by --set, list its checkpoints, and compare two output
// folders file by file (every byte of every CSV, VTK frame and index).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "harness.hpp"

namespace fracdem::test {

namespace fs = std::filesystem;

// A beam lattice pulled until beams break, checkpointed every 1000 of its 40000
// steps: about 1.5 s on one core, long enough to be interrupted or caught
// running (test_interrupts, test_hostile_use).
inline const char* kPulledBeamLattice =
    "fracdem: 1\nseed: 5\n"
    "model: {type: square_lattice, nx: 30, ny: 10, spacing: 1.0, density: 1.0}\n"
    "bonds: [{type: timoshenko_beam, E: 100.0, width: 0.3}]\n"
    "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.05, shape: 4}}, theta_max: 0.2}]\n"
    "loading:\n"
    "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}\n"
    "  - {type: velocity, group: {x_above: 28.5}, v: [0.02, 0], dofs: xyt}\n"
    "damping: {type: viscous, gamma: 0.2}\n"
    "integrator: {type: velocity_verlet, dt: 0.01}\n"
    "output: [{type: csv, every: 50}, {type: vtk, every: 2000}]\n"
    "checkpoint: {every: 1000, keep: 2}\n"
    "stop: {max_steps: 40000}\n";

// An empty folder of the test's own under the temporary directory: fracdem_<tag>_<pid>.
inline fs::path fresh_folder(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("fracdem_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// `fracdem run` with the given arguments (each one quoted); returns the exit
// status. `env` holds NAME=value settings for the child only, after
// OMP_NUM_THREADS=1 (which --threads overrides); the value is quoted, the name
// cannot be (a quoted '=' makes the shell take the word for a command).
inline int fracdem_run(const std::vector<std::string>& args, std::string* output = nullptr,
                       const std::vector<std::string>& env = {}) {
  std::string cmd = "OMP_NUM_THREADS=1";
  for (const auto& e : env) {
    const auto eq = e.find('=');
    cmd += ' ';
    cmd.append(e, 0, eq);
    cmd += '=';
    cmd += shell_quote(eq == std::string::npos ? std::string() : e.substr(eq + 1));
  }
  // Appended piece by piece: `" " + string` here trips a false -Wrestrict of GCC 12.
  cmd += ' ';
  cmd += fracdem_binary();
  cmd += " run";
  for (const auto& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  int status = 0;
  const std::string out = run_command(cmd, status);
  if (output) *output = out;
  return status;
}

// The checkpoints of a run folder, oldest first.
inline std::vector<fs::path> checkpoints_of(const fs::path& run) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(run / "checkpoints", ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".fdc") out.push_back(it->path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every output file of a run folder (not run.json and run.log, which hold wall
// times and the command line, nor the checkpoints), by name.
inline std::vector<std::string> output_files(const fs::path& run) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(run))
    if (e.is_regular_file() && e.path().filename() != "run.json" && e.path().filename() != "run.log")
      out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Byte-for-byte equality of the outputs of two runs; `what` names the comparison.
inline void expect_same_outputs(const fs::path& a, const fs::path& b, const std::string& what) {
  const auto fa = output_files(a), fb = output_files(b);
  EXPECT_EQ(fa, fb) << what << ": the runs wrote different files";
  int reported = 0;
  for (const auto& f : fa) {
    if (!fs::exists(b / f)) continue;
    if (read_bytes(a / f) != read_bytes(b / f) && reported++ < 5)
      ADD_FAILURE() << what << ": " << f << " differs between " << a << " and " << b;
  }
  EXPECT_GT(fa.size(), 1u) << what;
}

}  // namespace fracdem::test
