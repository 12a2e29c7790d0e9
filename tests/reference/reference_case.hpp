#pragma once
// The reference-test harness (LAMMPS's unittest/force-styles, for fracdem):
// one small YAML case per plugin under tests/reference/<family>/, holding a
// tiny scene, how its state is perturbed, how many steps to take, a tolerance,
// and the reference frames a replay must reproduce: named columns of numbers
// (forces, torques, energies, positions, per-bond results, observables).
//
// A case file is hand-written down to the line kReferenceMarker; below it,
// scripts/reference-generate writes the reference frames. Nothing below the
// marker is edited by hand: a change of physics is regenerated deliberately
// and reviewed as a diff.

#include <filesystem>
#include <string>
#include <vector>

namespace fracdem::reference {

inline constexpr const char* kReferenceMarker =
    "# ---- reference: written by scripts/reference-generate, not by hand ----";

struct Column {
  std::string name;
  std::vector<double> values;
};

// One recorded moment of a replay ("step0", "after", "built", "files").
struct Frame {
  std::string name;
  std::vector<Column> columns;
  void add(const std::string& n, std::vector<double> v) { columns.push_back({n, std::move(v)}); }
  void add(const std::string& n, double v) { columns.push_back({n, {v}}); }
  const Column* find(const std::string& n) const;
};

// Deterministic perturbation of the built state before step 0, so that forces
// and torques are not zero: each free component moves by a uniform draw in
// [-a, a] (a in units of the scene, rotation in radians).
struct Perturbation {
  unsigned long long seed = 1;
  double position = 0, rotation = 0, velocity = 0, angular_velocity = 0;
};

struct Case {
  std::filesystem::path path;
  std::string family;      // folder name: bond, contact, generator, ...
  std::string name;        // file stem
  std::string plugin;      // the plugin the case is about
  std::string scene;       // scene text
  int steps = 0;           // steps replayed after step 0
  double tolerance = 0;    // relative to the largest |value| of each column
  Perturbation perturb;
  std::vector<Frame> reference;  // empty until generated
  std::string head;        // the hand-written text above the marker
};

std::filesystem::path reference_dir();
// Every case of a family, sorted by name.
std::vector<std::filesystem::path> case_files(const std::string& family);
Case load_case(const std::filesystem::path& path);

// FRACDEM_REFERENCE_GENERATE=1 (scripts/reference-generate): write the
// reference frames instead of comparing with them.
bool generate_mode();
void write_reference(const Case& c, const std::vector<Frame>& frames);

// GoogleTest failures for every value of `got` farther from the case's
// reference than tolerance × (largest |reference| of its column), and for
// every frame or column missing on either side.
void expect_matches_reference(const Case& c, const std::vector<Frame>& got);
// Bit-for-bit equality of two replays (threads must not change a result).
void expect_identical(const std::vector<Frame>& a, const std::vector<Frame>& b, const std::string& what);

// Either writes the reference (generate mode) or compares with it.
void check_or_generate(const Case& c, const std::vector<Frame>& got);

}  // namespace fracdem::reference
