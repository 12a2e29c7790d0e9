#pragma once
// Reference cases (docs/writing-plugins.md, "Reference tests"; LAMMPS's
// unittest/force-styles, for fracdem): one small YAML case per plugin, holding
// a tiny scene, how its state is perturbed, how many steps to take, a
// tolerance, and the reference frames a replay must reproduce: named columns
// of numbers (forces, torques, energies, positions, per-bond results,
// observables, the numbers of the files an output writes).
//
// A case file is hand-written down to the line kReferenceMarker; below it the
// kit writes the reference frames when the test runs with
// FRACDEM_REFERENCE_GENERATE=1. Nothing below the marker is edited by hand: a
// change of physics is regenerated deliberately and reviewed as a diff.
//
// The kernel's own reference tests (tests/reference/test_reference.cpp) and a
// plugin author's use this same code; FRACDEM_REFERENCE_CASES in
// fracdem/testing.hpp makes one test per case file of a folder.

#include <string>
#include <vector>

#include "fracdem/testing/frame.hpp"
#include "fracdem/testing/scene.hpp"

namespace fracdem::testing {

inline constexpr const char* kReferenceMarker =
    "# ---- reference: written by scripts/reference-generate, not by hand ----";

// What a replay records, by the family's row of the family table (fracdem/families.hpp).
enum class ReplayKind { dynamics, generator, output };

struct Case {
  std::string path;
  std::string name;    // the file's stem
  std::string family;  // the plugin's family: the case's folder when that is a family name, else the plugin's own
  std::string plugin;  // the plugin the case is about; the scene must use it
  std::string scene;   // scene text
  int steps = 0;       // steps replayed after step 0
  double tolerance = 0;  // relative to the largest |value| of each column
  Perturbation perturb;
  std::vector<Frame> reference;  // empty until generated
  std::string head;    // the hand-written text above the marker
  ReplayKind kind = ReplayKind::dynamics;
};

// Reads a case file (throws std::runtime_error naming the file and the key).
Case load_case(const std::string& path);
// The case files (*.yaml) in `folder` and its subfolders, sorted; none if it does not exist.
std::vector<std::string> case_files(const std::string& folder);
// A GoogleTest-safe name of a case file: its stem with every other character than [A-Za-z0-9] as '_'.
std::string case_test_name(const std::string& path);

// --- Replays --------------------------------------------------------------
// Dynamics (bond, contact, wall, fracture, integrator, loading, damping,
// analysis): frame "step0" after prepare() (energies, forces, torques,
// per-bond and touching-contact results, observables) and frame "after"
// c.steps steps later (the same plus positions, velocities, rotations, the
// clock and the breaks).
std::vector<Frame> replay_dynamics(const Case& c, int threads);
// The dynamics replay cut in two: steps/2 steps, a checkpoint written to a
// file and read back, a fresh session of the scene restored from it, the
// remaining steps; frame "after" only.
std::vector<Frame> replay_dynamics_restarted(const Case& c);
// Generators: frame "built", the particles and bond tables as generated.
std::vector<Frame> replay_generator(const Case& c, int threads);
// Outputs: the scene run to its stop into a fresh folder; frame "files", every
// number of every file written (CSV columns, a text cell as its FNV-1a
// checksum; every point, cell and array of every .vtp; times and files of the .pvd).
std::vector<Frame> replay_output(const Case& c, int threads);
// The replay of the case's kind.
std::vector<Frame> replay(const Case& c, int threads);

// --- Comparisons ----------------------------------------------------------
// Every value of `got` farther from the reference than tolerance × (largest
// |reference| of its column), and every frame or column missing on either side.
std::vector<std::string> reference_differences(const Case& c, const std::vector<Frame>& got);

// FRACDEM_REFERENCE_GENERATE set (and not "0"): write references instead of comparing.
bool generate_mode();
// Rewrites the case file: its head, the marker, the frames.
void write_reference(const Case& c, const std::vector<Frame>& frames);

// The whole check of one case: the scene uses the plugin; the plain replay
// matches the reference (or, in generate mode, becomes it); the replay on two
// threads is bit for bit the plain one; for dynamics cases of at least two
// steps the replay restarted from a checkpoint ends bit for bit as the plain
// one. Returns every failure; empty: the case passes.
std::vector<std::string> check_case(const Case& c);
std::vector<std::string> check_case(const std::string& path);

}  // namespace fracdem::testing
