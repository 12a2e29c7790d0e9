// Failed writes, in the manner of SQLite's I/O error tests (docs/reliability.md
// "Full disks and failed writes"). FRACDEM_FAULT_WRITE=N makes the N-th write
// of the kernel's file layer fail half-way with ENOSPC; the sweep fails every
// write of a small run in turn: CSV rows, breaks, VTK frames, scene.pvd,
// run.json, scene.resolved.yaml, checkpoints and an analysis's cracks.csv.
// Each time the run must stop with exit 3 and a message naming the file and
// the reason, leave run.json saying "failed" with that reason, leave every
// file valid (whole CSV rows, readable frames, no temporary file), and a
// restart from its last checkpoint once the fault is gone must end with the
// bytes of the undisturbed run. A failed write of run.log is the exception:
// the run goes on with a warning naming run.log and the reason (run.json
// records it), and its outputs are those of the undisturbed run. "N+" keeps the disk full from the N-th write
// on; a real full tmpfs closes the loop where the machine allows mounting one.

#include <sys/mount.h>

#include <regex>

#include "readable_outputs.hpp"

using namespace fracdem::test;

namespace {

// A beam lattice pulled fast enough to break within its 3000 steps: rows,
// breaks, frames and checkpoints all written. About 0.1 s.
const char* kLattice =
    "fracdem: 1\nseed: 5\n"
    "model: {type: square_lattice, nx: 16, ny: 6, spacing: 1.0, density: 1.0}\n"
    "bonds: [{type: timoshenko_beam, E: 100.0, width: 0.3}]\n"
    "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}, theta_max: 0.2}]\n"
    "loading:\n"
    "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}\n"
    "  - {type: velocity, group: {x_above: 14.5}, v: [0.05, 0], dofs: xyt}\n"
    "damping: {type: viscous, gamma: 0.2}\n"
    "integrator: {type: velocity_verlet, dt: 0.01}\n"
    "output: [{type: csv, every: 250}, {type: vtk, every: 1000}]\n"
    "checkpoint: {every: 1000, keep: 2}\n"
    "stop: {max_steps: 3000}\n";

// A quasi-static transverse ply, shrunk: its analysis writes cracks.csv.
const char* kPly =
    "fracdem: 1\nseed: 3\n"
    "model: {type: transverse_ply, nx: 16, ny: 4, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
    "bonds:\n"
    "  - {type: central_spring, family: bulk, k: 1.0}\n"
    "  - {type: central_spring, family: interface, k: 1.0}\n"
    "fracture:\n"
    "  - {type: strain_rotation, family: bulk, eps_max: {weibull: {scale: 0.01, shape: 4}}}\n"
    "  - {type: strain_rotation, family: interface, eps_max: {weibull: {scale: 0.01, shape: 4}}, "
    "strength_factor: 3}\n"
    "integrator: {type: velocity_verlet, dt: 0.2}\n"
    "loading: [{type: stretch, group: {name: rails}, axis: x, strain_rate: 1.0}]\n"
    "damping: {type: viscous, gamma: 0.3}\n"
    "quasi_static: {strain_step: 1.0e-3, max_strain: 0.016, affine: true}\n"
    "analyses: [{type: transverse_ply}]\n"
    "output: [{type: csv, every: 1}, {type: vtk, every: 5}]\n"
    "checkpoint: {every: 5, keep: 2}\n"
    "stop: {max_steps: 1000000}\n";

class WriteFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fresh_folder("write_faults");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }

  // Writes the scene, runs it undisturbed into ref/ and returns its number of writes.
  long long reference(const std::string& name, const char* text) {
    scene_ = root_ / (name + ".yaml");
    std::ofstream(scene_) << text;
    ref_ = root_ / (name + "_ref");
    std::string log;
    EXPECT_EQ(fracdem_run({scene_.string(), "--out", ref_.string(), "--quiet"}, &log, {"FRACDEM_FAULT_WRITE=count"}), 0)
        << log;
    std::smatch m;
    const std::regex count("FRACDEM_FAULT_WRITE: ([0-9]+) writes");
    EXPECT_TRUE(std::regex_search(log, m, count)) << log;
    return m.empty() ? 0 : std::stoll(m[1].str());
  }

  // The state a failed run must leave, then the restart that must complete it.
  void expect_failed_cleanly(const fs::path& out, int status, const std::string& log, const std::string& what) {
    EXPECT_EQ(status, 3) << what << "\n" << log;
    EXPECT_NE(log.find("No space left on device"), std::string::npos) << what << ": the message names no reason\n"
                                                                       << log;
    const bool started = log.find("nothing was run") == std::string::npos;
    if (started) {
      ASSERT_TRUE(fs::exists(out / "run.json")) << what;
      const std::string run = read_bytes(out / "run.json");
      EXPECT_NE(run.find("\"status\": \"failed\""), std::string::npos) << what << "\n" << run;
      EXPECT_NE(run.find("No space left on device"), std::string::npos) << what << ": run.json has no reason";
    }
    expect_readable_outputs(out, what);
  }

  void expect_restart_matches_the_reference(const fs::path& out, const std::string& what) {
    std::vector<std::string> args = {scene_.string(), "--out", out.string(), "--quiet"};
    if (!checkpoints_of(out).empty()) args.insert(args.end(), {"--restart", (out / "checkpoints").string()});
    std::string log;
    ASSERT_EQ(fracdem_run(args, &log), 0) << what << ", restarted\n" << log;
    expect_same_outputs(ref_, out, what + ", restarted");
  }

  void sweep(const std::string& name, const char* text) {
    const long long writes = reference(name, text);
    ASSERT_GE(writes, 20) << "the run writes too little for the sweep to mean much";
    int completed = 0, log_faults = 0;
    for (long long n = 1; n <= writes; ++n) {
      const fs::path out = root_ / (name + "_fault" + std::to_string(n));
      const std::string what = name + ", write " + std::to_string(n) + " of " + std::to_string(writes) + " failed";
      std::string log;
      const int status = fracdem_run({scene_.string(), "--out", out.string(), "--quiet"}, &log,
                                     {"FRACDEM_FAULT_WRITE=" + std::to_string(n)});
      const bool log_write = log.find("run.log: No space left on device; the run goes on") != std::string::npos;
      if (log_write) {
        // run.log's own writes: the opening lines, a warning, the final line (the last write of all).
        ++log_faults;
        EXPECT_EQ(status, 0) << what << ": a failed run.log write stopped the run\n" << log;
        expect_same_outputs(ref_, out, what);
        const std::string run = read_bytes(out / "run.json");
        EXPECT_NE(run.find("\"status\": \"completed\""), std::string::npos) << what << "\n" << run;
        if (n < writes) {
          EXPECT_NE(run.find("run.log: No space left on device"), std::string::npos) << what << "\n" << run;
        }
      } else if (status == 0) {
        // Only the final run.json (the write before run.log's final line) may fail
        // unseen: written again at once, nothing lost.
        ++completed;
        EXPECT_EQ(n, writes - 1) << what << ": the run reported success\n" << log;
        expect_same_outputs(ref_, out, what);
      } else {
        expect_failed_cleanly(out, status, log, what);
        expect_restart_matches_the_reference(out, what);
      }
      if (HasFailure()) return;  // the first failing write says it all
      fs::remove_all(out);
    }
    EXPECT_LE(completed, 1);
    EXPECT_GE(log_faults, 2) << "the sweep never hit run.log's first and last writes";
  }

  fs::path root_, scene_, ref_;
};

TEST_F(WriteFaults, EveryWriteOfADynamicRunFailsCleanly) { sweep("lattice", kLattice); }

TEST_F(WriteFaults, EveryWriteOfAQuasiStaticRunWithAnAnalysisFileFailsCleanly) { sweep("ply", kPly); }

// A disk that stays full: every write from the N-th on fails, and still
// run.json says why (the folder's space reserve is freed for it).
TEST_F(WriteFaults, ADiskThatStaysFullStillRecordsTheFailure) {
  const long long writes = reference("lattice", kLattice);
  ASSERT_GE(writes, 20);
  // writes - 2: the last write before the final run.json (writes - 1) and run.log's final line (writes).
  for (long long n : {2LL, writes / 4, writes / 2, 3 * writes / 4, writes - 2}) {
    const fs::path out = root_ / ("full" + std::to_string(n));
    const std::string what = "full from write " + std::to_string(n) + " of " + std::to_string(writes);
    std::string log;
    const int status = fracdem_run({scene_.string(), "--out", out.string(), "--quiet"}, &log,
                                   {"FRACDEM_FAULT_WRITE=" + std::to_string(n) + "+"});
    expect_failed_cleanly(out, status, log, what);
    expect_restart_matches_the_reference(out, what);
  }
}

// The real thing where the machine lets the test mount a small tmpfs (root in
// a container with CAP_SYS_ADMIN): the run fills it, stops with the reason,
// and a copy of the folder on a disk with room continues to the reference.
TEST_F(WriteFaults, ARealFullFileSystem) {
  reference("lattice", kLattice);
  const fs::path mnt = root_ / "tmpfs";
  fs::create_directories(mnt);
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(ref_))
    if (e.is_regular_file()) bytes += e.file_size();
  const std::string size = "size=" + std::to_string(bytes / 2 / 4096 * 4096);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, size.c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "): needs root with CAP_SYS_ADMIN";
  const fs::path out = mnt / "out";
  std::string log;
  const int status = fracdem_run({scene_.string(), "--out", out.string(), "--quiet"}, &log);
  expect_failed_cleanly(out, status, log, "a tmpfs of half the run's size");
  const fs::path copy = root_ / "copied";
  fs::copy(out, copy, fs::copy_options::recursive);
  ::umount(mnt.c_str());
  expect_restart_matches_the_reference(copy, "the full tmpfs's folder, copied");
}

}  // namespace
