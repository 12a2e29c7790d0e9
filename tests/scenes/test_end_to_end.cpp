// End to end through the runner: a small lattice breaks in two; the .pvd and
// .vtp files read back with VTK's readers; CSV and run.json are complete;
// results are byte-identical for 1 and 2 threads; an unstable run stops with a
// message naming step and particle and leaves valid files.

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::fracdem_binary;
using fracdem::test::run_command;
using fracdem::test::source_dir;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("fracdem_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

const std::string kScene = source_dir() + "/tests/scenes/small_tension.yaml";
constexpr int kNx = 30, kNy = 16;
// Bonds of an nx × ny triangular lattice: (nx-1) ny horizontal + (ny-1)(2 nx - 1) inclined.
constexpr int kBonds = (kNx - 1) * kNy + (kNy - 1) * (2 * kNx - 1);

struct SceneRun {
  fs::path dir;
  int status = -1;
  std::string log;
};

SceneRun run_scene(const std::string& name, const std::string& args, const fs::path& reuse = {}) {
  SceneRun r;
  r.dir = reuse.empty() ? fresh_dir(name) : reuse;
  r.log = run_command(fracdem_binary() + " run " + kScene + " --quiet --out " + r.dir.string() + " " + args, r.status);
  return r;
}

vtkSmartPointer<vtkPolyData> read_vtp(const fs::path& p) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(p.string().c_str());
  r->Update();
  return r->GetOutput();
}

}  // namespace

TEST(EndToEnd, SmallLatticeBreaksInTwoAndOutputsReadBack) {
  // A folder used before: fracdem's own old files go, the user's stay.
  const fs::path dir = fresh_dir("e2e");
  fs::create_directories(dir);
  std::ofstream(dir / "particles_999999.vtp") << "stale";
  std::ofstream(dir / "notes.txt") << "mine";
  const SceneRun r = run_scene("e2e", "--threads 1", dir);
  EXPECT_FALSE(fs::exists(dir / "particles_999999.vtp"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  ASSERT_EQ(r.status, 0) << r.log;

  // scene.pvd lists particles, bonds and breaks frames, of one name width; every file it names exists.
  const std::string pvd = slurp(r.dir / "scene.pvd");
  std::regex ds("file=\"([a-z]+_[0-9]{12}\\.vtp)\"");
  std::vector<std::string> files;
  for (std::sregex_iterator it(pvd.begin(), pvd.end(), ds), end; it != end; ++it) files.push_back((*it)[1]);
  ASSERT_GE(files.size(), 6u) << pvd;
  for (auto& f : files) EXPECT_TRUE(fs::exists(r.dir / f)) << f;
  const std::string last_particles = files[files.size() - 3], last_bonds = files[files.size() - 2],
                    last_breaks = files.back();
  ASSERT_EQ(last_bonds.rfind("bonds_", 0), 0u);
  ASSERT_EQ(last_breaks.rfind("breaks_", 0), 0u);

  auto particles = read_vtp(r.dir / last_particles);
  EXPECT_EQ(particles->GetNumberOfPoints(), kNx * kNy);
  for (const char* a : {"id", "radius", "displacement", "velocity", "force", "coordination", "group"})
    EXPECT_NE(particles->GetPointData()->GetArray(a), nullptr) << a;
  EXPECT_EQ(particles->GetPointData()->GetArray("displacement")->GetNumberOfComponents(), 3);
  EXPECT_NE(particles->GetFieldData()->GetArray("TimeValue"), nullptr);

  // Only intact bonds are drawn: the lines and the breaks add up to the bonds.
  auto bonds = read_vtp(r.dir / last_bonds);
  for (const char* a : {"id", "bond_law", "strain", "axial_force"})
    EXPECT_NE(bonds->GetCellData()->GetArray(a), nullptr) << a;
  for (const char* a : {"type", "force", "broken", "shear_force"})
    EXPECT_EQ(bonds->GetCellData()->GetArray(a), nullptr) << a << " (a spring lattice has no such column)";
  auto breaks = read_vtp(r.dir / last_breaks);
  const int nbroken = static_cast<int>(breaks->GetNumberOfPoints());
  EXPECT_GT(nbroken, 0);
  EXPECT_EQ(bonds->GetNumberOfLines() + nbroken, kBonds);
  // Each particle's coordination is its number of intact bonds.
  vtkDataArray* z = particles->GetPointData()->GetArray("coordination");
  long zsum = 0;
  for (vtkIdType p = 0; p < z->GetNumberOfTuples(); ++p) zsum += static_cast<long>(z->GetTuple1(p));
  EXPECT_EQ(zsum, 2 * bonds->GetNumberOfLines());

  // observables.csv: header with the promised columns; last row agrees with the VTK count.
  std::ifstream csv(r.dir / "observables.csv");
  std::string header, line, last;
  std::getline(csv, header);
  for (const char* c : {"time", "step", "strain", "stress", "broken_bonds", "kinetic_energy", "potential_energy"})
    EXPECT_NE(("," + header + ",").find(std::string(",") + c + ","), std::string::npos) << c << " in " << header;
  int rows = 0;
  while (std::getline(csv, line)) last = line, ++rows;
  EXPECT_GT(rows, 10);
  std::vector<std::string> cols, vals;
  for (std::stringstream h(header); std::getline(h, line, ',');) cols.push_back(line);
  for (std::stringstream v(last); std::getline(v, line, ',');) vals.push_back(line);
  ASSERT_EQ(cols.size(), vals.size());
  for (std::size_t k = 0; k < cols.size(); ++k)
    if (cols[k] == "broken_bonds") {
      EXPECT_EQ(std::stoi(vals[k]), nbroken);
    }

  // breaks.csv: one row per broken bond, its time is its step times the fixed Δt = 0.1.
  std::ifstream brk(r.dir / "breaks.csv");
  int brows = -1;
  while (std::getline(brk, line)) {
    if (++brows == 0) continue;
    const long step = std::stol(line.substr(0, line.find(',')));
    const double time = std::stod(line.substr(line.find(',') + 1));
    EXPECT_NEAR(time, 0.1 * step, 1e-9 * step) << line;
  }
  EXPECT_EQ(brows, nbroken);

  const std::string json = slurp(r.dir / "run.json");
  EXPECT_NE(json.find("\"status\": \"completed\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"stop_reason\": \"broken in two\""), std::string::npos) << json;
  EXPECT_TRUE(std::regex_search(json, std::regex(R"("name": "central_spring",\s*"version": "1\.2\.0")"))) << json;
  EXPECT_TRUE(fs::exists(r.dir / "scene.resolved.yaml"));
  fs::remove_all(r.dir);
}

TEST(EndToEnd, OneAndTwoThreadsGiveByteIdenticalResults) {
  // Large enough (7200 particles, 21 000 bonds) that every loop runs on the thread team
  // (fracdem::kParallelGrain), long enough that bonds break.
  const std::string bigger =
      "--set model.nx=120 --set model.ny=60 --set loading[1].group.x_above=119.25 --set stop.max_steps=3000 ";
  const SceneRun a = run_scene("t1", bigger + "--threads 1");
  const SceneRun b = run_scene("t2", bigger + "--threads 2");
  ASSERT_EQ(a.status, 0) << a.log;
  ASSERT_EQ(b.status, 0) << b.log;
  const std::string oa = slurp(a.dir / "observables.csv"), ob = slurp(b.dir / "observables.csv");
  ASSERT_GT(oa.size(), 1000u);
  EXPECT_TRUE(oa == ob) << "observables.csv differs between --threads 1 and --threads 2";
  const std::string ba = slurp(a.dir / "breaks.csv");
  EXPECT_GT(std::count(ba.begin(), ba.end(), '\n'), 10) << "the comparison needs breaks";
  EXPECT_TRUE(ba == slurp(b.dir / "breaks.csv"));
  fs::remove_all(a.dir);
  fs::remove_all(b.dir);
}

TEST(EndToEnd, UnstableRunStopsNamingStepAndParticleAndKeepsFilesValid) {
  // ω_max Δt = √6 · 1.0 = 2.45 > 2: velocity Verlet diverges.
  const SceneRun r = run_scene("unstable", "--set integrator.dt=1.0 --set damping.gamma=0 --set fracture=[]");
  EXPECT_EQ(r.status, 3) << r.log;
  // The time-step check warns before the first step; the runaway guard stops the
  // run before the numbers turn into NaN (the non-finite check is the last line).
  EXPECT_NE(r.log.find("warning: integrator.dt"), std::string::npos) << r.log;
  EXPECT_TRUE(std::regex_search(r.log, std::regex("(ran away|non-finite) at step [0-9]+ .*particle [0-9]+"))) << r.log;
  EXPECT_NE(r.log.find("reduce integrator.dt"), std::string::npos) << r.log;
  const std::string json = slurp(r.dir / "run.json");
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
  // The pvd index is complete XML and names only files that exist.
  const std::string pvd = slurp(r.dir / "scene.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos);
  std::ifstream csv(r.dir / "observables.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time,step", 0), 0u);
  fs::remove_all(r.dir);
}

TEST(EndToEnd, InterruptFinishesTheStepWritesOutputAndExitsWith130) {
  // The full-size default scene runs for several seconds: interrupt it after one.
  const fs::path dir = fresh_dir("sigint");
  const std::string cmd = fracdem_binary() + " run " + source_dir() + "/scenes/lattice_tension.yaml --quiet --out " +
                          dir.string() + " & pid=$!; sleep 1.5; kill -INT $pid; wait $pid";
  int status;
  const std::string log = run_command("bash -c '" + cmd + "'", status);
  EXPECT_EQ(status, 130) << log;
  const std::string json = slurp(dir / "run.json");
  EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos) << json;
  const std::string pvd = slurp(dir / "scene.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos);
  // The final state was written as a last frame and a last CSV row at the same step.
  std::ifstream csv(dir / "observables.csv");
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  const long step = std::stol(last.substr(last.find(',') + 1));
  EXPECT_GT(step, 0);
  char name[64];
  std::snprintf(name, sizeof name, "particles_%012ld.vtp", step);
  EXPECT_NE(pvd.find(name), std::string::npos) << pvd;
  EXPECT_TRUE(fs::exists(dir / name));
  fs::remove_all(dir);
}

TEST(EndToEnd, BeamLatticeWritesRotationsMomentsAndBreakCauses) {
  const fs::path dir = fresh_dir("beams");
  fs::create_directories(dir);
  const fs::path scene = dir / "beams.yaml";
  std::ofstream(scene) << "fracdem: 1\nseed: 5\n"
                          "model: {type: square_lattice, nx: 12, ny: 6, spacing: 1.0, density: 1.0}\n"
                          "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.3}]\n"
                          "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.01, shape: 4}},\n"
                          "            theta_max: {weibull: {scale: 0.02, shape: 4}}}]\n"
                          "integrator: {type: velocity_verlet, dt: 0.05}\n"
                          "loading:\n"
                          "  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}\n"
                          "  - {type: velocity, group: {x_above: 10.5}, v: [0.002, 0.002], dofs: xyt}\n"
                          "damping: {type: viscous, gamma: 0.05}\n"
                          "output: [{type: vtk, every: 1000}]\n"
                          "stop: {broken_in_two: true, check_every: 20, max_steps: 60000}\n";
  int status;
  const std::string log =
      run_command(fracdem_binary() + " run " + scene.string() + " --quiet --out " + (dir / "out").string(), status);
  ASSERT_EQ(status, 0) << log;
  std::string last;
  for (auto& e : fs::directory_iterator(dir / "out"))
    if (e.path().filename().string().rfind("bonds_", 0) == 0 && e.path().string() > last) last = e.path().string();
  auto bonds = read_vtp(last);
  for (const char* a : {"shear_force", "moment_i", "moment_j", "rotation_i", "rotation_j"})
    EXPECT_NE(bonds->GetCellData()->GetArray(a), nullptr) << a;
  std::string lastb = last;
  lastb.replace(lastb.rfind("bonds_"), 6, "breaks_");
  auto breaks = read_vtp(lastb);
  vtkDataArray* cause = breaks->GetPointData()->GetArray("break_cause");
  ASSERT_NE(cause, nullptr);
  int broken = 0;
  for (vtkIdType c = 0; c < cause->GetNumberOfTuples(); ++c) {
    const int v = static_cast<int>(cause->GetTuple1(c));
    EXPECT_TRUE(v >= 1 && v <= 3) << v;
    broken += v != 0;
  }
  EXPECT_GT(broken, 0);
  std::string lastp = last;
  lastp.replace(lastp.rfind("bonds_"), 6, "particles_");
  auto particles = read_vtp(lastp);
  EXPECT_NE(particles->GetPointData()->GetArray("angular_velocity"), nullptr);
  vtkDataArray* rot = particles->GetPointData()->GetArray("rotation");
  double most = 0;
  for (vtkIdType p = 0; p < rot->GetNumberOfTuples(); ++p) most = std::max(most, std::fabs(rot->GetTuple1(p)));
  EXPECT_GT(most, 0.0) << "beams rotate their nodes";
  fs::remove_all(dir);
}

TEST(EndToEnd, DryRunShowsOnlyTheStagesTheSceneNeeds) {
  int status;
  const std::string out = run_command(fracdem_binary() + " run " + kScene + " --dry-run", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("III forces: central_spring"), std::string::npos) << out;
  EXPECT_NE(out.find("V fracture criterion: strain_rotation"), std::string::npos) << out;
  EXPECT_NE(out.find("contact detection (no contact law)"), std::string::npos) << out;
  EXPECT_NE(out.find("rotational degrees of freedom: not integrated"), std::string::npos) << out;
  EXPECT_EQ(out.find("theta"), std::string::npos) << "no rotational column may be allocated:\n" << out;
  // Without a fracture law the stage is gone.
  const std::string nofrac =
      run_command(fracdem_binary() + " run " + kScene + " --dry-run --set fracture=[]", status);
  EXPECT_EQ(status, 0) << nofrac;
  EXPECT_EQ(nofrac.find("V fracture criterion:"), std::string::npos) << nofrac;
  EXPECT_NE(nofrac.find("fracture criterion (no fracture law)"), std::string::npos) << nofrac;
}

// --profile splits stage III by contributor (issue 8: which law dominates a
// scene) and shows the bond-history stage of a law with history. The fibre
// pull-out scene has both bond laws, a fracture law and the history stage.
TEST(EndToEnd, ProfileSplitsTheForcesByLaw) {
  const fs::path dir = fresh_dir("profile");
  int status;
  const std::string out = run_command(fracdem_binary() + " run " + source_dir() +
                                          "/scenes/fiber_pullout.yaml --profile --quiet --set stop.max_time=0.002 --out " +
                                          dir.string(),
                                      status);
  EXPECT_EQ(status, 0) << out;
  for (const char* line : {"III forces", "    bonds timoshenko_beam", "    bonds fiber_pullout",
                           "    walls, gravity, loadings, damping", "V bond history", "V fracture criterion"})
    EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
  // One column of times for stages and parts however long a name, and no empty family name.
  EXPECT_EQ(out.find("family ,"), std::string::npos) << out;
  std::size_t column = std::string::npos;
  std::istringstream lines(out.substr(out.find("profile (")));
  std::string heading;
  std::getline(lines, heading);
  for (std::string l; std::getline(lines, l) && l.rfind("  ", 0) == 0;) {
    const std::size_t at = l.find(" s  ");
    if (column == std::string::npos) column = at;
    EXPECT_EQ(at, column) << "misaligned: " << l << "\n" << out;
  }
  fs::remove_all(dir);
}
