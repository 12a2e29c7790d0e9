// Fuzz target for the checkpoint reader (docs/fuzzing.md, docs/reliability.md):
// any bytes go through parse_checkpoint(), the reader `fracdem run --restart`
// uses; what parses is restored into a fresh build of a small scene (with
// --allow-changes, so that the state itself is tried, not only the header) and
// stepped a few times. A CheckpointError or another std::exception is the
// expected answer to damage; a crash, a sanitizer report, an abort or a hang
// is a bug.
//
// The seeds (seeds/checkpoint_reader/) are real checkpoints of kScene, written
// by the runner; tests/fuzz/make_checkpoint_seeds writes them again whenever
// the checkpoint layout changes.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "checkpoint_file.hpp"
#include "plugin_catalog.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace {

// Beams that break, contacts between the pieces, the adaptive Gear integrator
// (its derivatives are in the checkpoint) and a pin with its own rotation.
const char* kScene =
    "fracdem: 1\nseed: 3\n"
    "model: {type: square_lattice, nx: 5, ny: 3, spacing: 1.0, radius: 0.5, density: 1.0}\n"
    "bonds: [{type: timoshenko_beam, E: 100.0, width: 0.3}]\n"
    "contacts: [{type: hertz_disk, E: 1000.0, nu: 0.25, mu: 0.3, kt_ratio: 0.5}]\n"
    "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}, theta_max: 0.1}]\n"
    "loading:\n"
    "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}\n"
    "  - {type: pin, group: {x_above: 3.5}, pin: [5.0, 1.0], v: [1.0, 0.2], joints: hinged}\n"
    "integrator: {type: gear5, dt: 0.005, tolerance: 1.0e-4, dt_min: 1.0e-6, dt_max: 0.01}\n"
    "stop: {max_steps: 1000}\n";

struct Fixture {
  fracdem::PluginCatalog catalog;
  std::unique_ptr<fracdem::Scene> scene;
  Fixture() {
    fracdem::Diagnostics diag;
    scene = std::make_unique<fracdem::Scene>(fracdem::load_scene_text(kScene, "fuzz-checkpoint-scene", {}, catalog, diag));
    if (!diag.empty()) {
      std::fprintf(stderr, "%s", diag.format().c_str());
      std::abort();  // the fixture itself must be valid
    }
  }
};

Fixture& fixture() {
  static Fixture* f = new Fixture();  // never destroyed: the plugins stay loaded
  return *f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  // The checksum is repaired when the end marker is in place: a mutation inside
  // the file then reaches the section parser and restore() instead of stopping
  // at the checksum (whose refusals tests/reliability/test_checkpoint_file.cpp
  // covers byte by byte).
  if (size >= 24 && bytes.compare(size - 8, 8, "FRACDEME") == 0) {
    const std::uint64_t sum = fracdem::checkpoint_checksum(bytes.data(), size - 16);
    std::memcpy(bytes.data() + size - 16, &sum, 8);
  }
  std::vector<fracdem::CheckpointSection> sections;
  try {
    sections = fracdem::parse_checkpoint(bytes, "fuzz.fdc");
  } catch (const fracdem::CheckpointError&) {
    return 0;  // refused: the expected answer to damage
  }
  try {
    fracdem::Simulation sim(*fixture().scene, fixture().catalog);
    sim.restore(sections, "fuzz.fdc", true);
    for (int k = 0; k < 3; ++k) sim.step();
  } catch (const std::exception&) {
    // Refused by restore() (another model, a missing section) or stopped by a
    // non-finite state: both are answers, not crashes.
  }
  return 0;
}
