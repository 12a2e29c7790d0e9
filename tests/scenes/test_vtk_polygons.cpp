// VTK output of polygon particles: polygons_NNNNNN.vtp holds one polygon cell per
// polygon particle at its world vertices (x, y) + R(θ) v of the frame, with the
// particle's values as cell data, and has its own part in scene.pvd; the
// particles file keeps one vertex per particle and says how many vertices each
// has; disks of a mixed scene stay in the particles file only; scenes without
// polygons (or with polygons: false) write no polygons file; old polygon frames
// in the output folder are removed. Read back with VTK's XML reader.

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "harness.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("fracdem_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

vtkSmartPointer<vtkPolyData> read_vtp(const fs::path& p) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(p.string().c_str());
  r->Update();
  return r->GetOutput();
}

// 5 × 4 polygons moving at v = (0.5, −0.25) and turning at ω = 2 (no contacts: free motion).
std::string polygon_scene(const std::string& vtk) {
  return "fracdem: 1\nseed: 9\n"
         "model: {type: random_polygons, nx: 5, ny: 4, spacing: 1.0, density: 2, jitter: 0.8}\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\n"
         "loading: [{type: initial_velocity, group: {all: true}, v: [0.5, -0.25], omega: 2.0}]\n"
         "output: [{type: vtk, every: 5, " + vtk + "}]\n"
         "stop: {max_steps: 10}\n";
}

fracdem::RunResult run(fracdem::test::Built& b, const fs::path& dir) {
  fracdem::RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  return b.sim->run(o);
}

// (part, name, file) of every DataSet in scene.pvd.
std::vector<std::tuple<int, std::string, std::string>> datasets(const fs::path& dir) {
  const std::string pvd = fracdem::test::read_file(dir / "scene.pvd");
  std::regex ds("part=\"([0-9]+)\" name=\"([a-z]+)\" file=\"([a-z]+_[0-9]{12}\\.vtp)\"");
  std::vector<std::tuple<int, std::string, std::string>> v;
  for (std::sregex_iterator it(pvd.begin(), pvd.end(), ds), end; it != end; ++it)
    v.emplace_back(std::stoi((*it)[1]), (*it)[2], (*it)[3]);
  return v;
}

// Checks every polygon cell of the file against the state: ids, vertex positions, cell data.
void expect_polygons_match(vtkPolyData* g, const fracdem::ParticleState& P) {
  vtkDataArray* id = g->GetCellData()->GetArray("id");
  ASSERT_NE(id, nullptr);
  for (const char* a : {"radius", "displacement", "velocity", "force", "rotation", "angular_velocity"})
    EXPECT_NE(g->GetCellData()->GetArray(a), nullptr) << a;
  vtkDataArray* rot = g->GetCellData()->GetArray("rotation");
  vtkDataArray* vel = g->GetCellData()->GetArray("velocity");
  vtkNew<vtkIdList> pts;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    const auto p = static_cast<std::size_t>(id->GetTuple1(c));
    ASSERT_LT(p, P.n);
    const int type = g->GetCellType(c);  // vtkPolyData names 3- and 4-vertex polys triangles and quads
    EXPECT_TRUE(type == VTK_POLYGON || type == VTK_QUAD || type == VTK_TRIANGLE) << type;
    g->GetCellPoints(c, pts);
    ASSERT_EQ(static_cast<std::size_t>(pts->GetNumberOfIds()), P.vertex_count(p)) << "cell " << c;
    const double th = P.theta[p], cs = std::cos(th), sn = std::sin(th);
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k) {
      const std::size_t v = P.vertex_offset[p] + static_cast<std::size_t>(k);
      double xyz[3];
      g->GetPoint(pts->GetId(k), xyz);
      EXPECT_NEAR(xyz[0], P.x[p] + cs * P.vertex_x[v] - sn * P.vertex_y[v], 1e-12) << "polygon " << p << " vertex " << k;
      EXPECT_NEAR(xyz[1], P.y[p] + sn * P.vertex_x[v] + cs * P.vertex_y[v], 1e-12) << "polygon " << p << " vertex " << k;
      EXPECT_EQ(xyz[2], 0.0);
    }
    EXPECT_DOUBLE_EQ(rot->GetTuple1(c), P.theta[p] - P.theta0[p]);
    EXPECT_DOUBLE_EQ(vel->GetComponent(c, 0), P.vx[p]);
  }
}

TEST(VtkPolygons, PolygonCellsAtTheirPositionAndAngle) {
  const fs::path dir = fresh_dir("vtk_polygons");
  fs::create_directories(dir);
  std::ofstream(dir / "polygons_999999.vtp") << "stale";
  auto b = fracdem::test::build(polygon_scene("compression: none"));
  const auto start = b.world().particles;  // step 0: θ = 0
  const auto r = run(b, dir);
  ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  EXPECT_FALSE(fs::exists(dir / "polygons_999999.vtp"));
  const auto& P = b.world().particles;
  ASSERT_EQ(P.n, 20u);
  ASSERT_NEAR(P.theta[0], 0.2, 1e-12);  // 10 steps at ω = 2, dt = 0.01

  // Three frames (steps 0, 5, 10), each with particles, bonds and polygons as parts 0, 1, 2.
  const auto ds = datasets(dir);
  ASSERT_EQ(ds.size(), 9u) << fracdem::test::read_file(dir / "scene.pvd");
  const char* names[] = {"particles", "bonds", "polygons"};
  for (std::size_t k = 0; k < ds.size(); ++k) {
    EXPECT_EQ(std::get<0>(ds[k]), static_cast<int>(k % 3));
    EXPECT_EQ(std::get<1>(ds[k]), names[k % 3]);
    EXPECT_TRUE(fs::exists(dir / std::get<2>(ds[k]))) << std::get<2>(ds[k]);
  }
  EXPECT_EQ(std::get<2>(ds[2]), "polygons_000000000000.vtp");
  EXPECT_EQ(std::get<2>(ds[8]), "polygons_000000000010.vtp");

  // The last frame against the final state, the first against the generated one.
  auto last = read_vtp(dir / "polygons_000000000010.vtp");
  EXPECT_EQ(last->GetNumberOfPolys(), 20);
  EXPECT_EQ(last->GetNumberOfCells(), 20);
  EXPECT_EQ(static_cast<std::size_t>(last->GetNumberOfPoints()), P.vertex_x.size());
  expect_polygons_match(last, P);
  auto first = read_vtp(dir / "polygons_000000000000.vtp");
  ASSERT_EQ(first->GetNumberOfCells(), 20);
  expect_polygons_match(first, start);

  // One vertex: polygon 7's vertex 2, turned by θ = ω t = 0.2 about its centroid, which moved by v t.
  const std::size_t p = 7, v = start.vertex_offset[p] + 2;
  const double t = 0.1, th = 2.0 * t;
  const double ex = start.x[p] + 0.5 * t + std::cos(th) * start.vertex_x[v] - std::sin(th) * start.vertex_y[v];
  const double ey = start.y[p] - 0.25 * t + std::sin(th) * start.vertex_x[v] + std::cos(th) * start.vertex_y[v];
  vtkNew<vtkIdList> pts;
  last->GetCellPoints(static_cast<vtkIdType>(p), pts);
  double xyz[3];
  last->GetPoint(pts->GetId(2), xyz);
  EXPECT_NEAR(xyz[0], ex, 1e-12);
  EXPECT_NEAR(xyz[1], ey, 1e-12);

  // The particles file: one vertex cell per particle, with the vertex counts.
  auto particles = read_vtp(dir / "particles_000000000010.vtp");
  EXPECT_EQ(particles->GetNumberOfPoints(), 20);
  EXPECT_EQ(particles->GetNumberOfVerts(), 20);
  vtkDataArray* nv = particles->GetPointData()->GetArray("vertices");
  ASSERT_NE(nv, nullptr);
  for (std::size_t q = 0; q < P.n; ++q) EXPECT_EQ(nv->GetTuple1(static_cast<vtkIdType>(q)), P.vertex_count(q));
  fs::remove_all(dir);
}

TEST(VtkPolygons, DisksOfAMixedSceneStayInTheParticlesFile) {
  auto b = fracdem::test::build(polygon_scene("compression: zlib, bonds: false"));
  // Particles 3 and 11 become disks: their vertex ranges go.
  auto& P = b.world().particles;
  for (std::size_t d : {11u, 3u}) {
    const auto lo = P.vertex_offset[d], hi = P.vertex_offset[d + 1];
    P.vertex_x.erase(P.vertex_x.begin() + lo, P.vertex_x.begin() + hi);
    P.vertex_y.erase(P.vertex_y.begin() + lo, P.vertex_y.begin() + hi);
    for (std::size_t q = d + 1; q <= P.n; ++q) P.vertex_offset[q] -= hi - lo;
  }
  ASSERT_EQ(P.vertex_count(3), 0u);
  const fs::path dir = fresh_dir("vtk_mixed");
  ASSERT_EQ(run(b, dir).status, fracdem::RunStatus::Completed);
  const auto ds = datasets(dir);
  ASSERT_EQ(ds.size(), 6u);  // no bonds: particles part 0, polygons part 1
  EXPECT_EQ(std::get<0>(ds[1]), 1);
  EXPECT_EQ(std::get<1>(ds[1]), "polygons");
  auto g = read_vtp(dir / "polygons_000000000010.vtp");
  ASSERT_EQ(g->GetNumberOfCells(), 18);
  expect_polygons_match(g, P);
  vtkDataArray* id = g->GetCellData()->GetArray("id");
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    EXPECT_NE(id->GetTuple1(c), 3.0);
    EXPECT_NE(id->GetTuple1(c), 11.0);
  }
  auto particles = read_vtp(dir / "particles_000000000010.vtp");
  EXPECT_EQ(particles->GetNumberOfVerts(), 20);
  vtkDataArray* nv = particles->GetPointData()->GetArray("vertices");
  ASSERT_NE(nv, nullptr);
  EXPECT_EQ(nv->GetTuple1(3), 0.0);
  EXPECT_EQ(nv->GetTuple1(11), 0.0);
  EXPECT_GE(nv->GetTuple1(4), 3.0);
  fs::remove_all(dir);
}

TEST(VtkPolygons, NoPolygonFileWithoutPolygonsOrWhenSwitchedOff) {
  auto off = fracdem::test::build(polygon_scene("polygons: false"));
  const fs::path d1 = fresh_dir("vtk_poly_off");
  ASSERT_EQ(run(off, d1).status, fracdem::RunStatus::Completed);
  EXPECT_FALSE(fs::exists(d1 / "polygons_000000000000.vtp"));
  EXPECT_EQ(datasets(d1).size(), 6u);

  auto disks = fracdem::test::build(
      "fracdem: 1\nseed: 5\nmodel: {type: random_disks, nx: 4, ny: 3, spacing: 1.0, r_min: 0.3, r_max: 0.4, density: 1}\n"
      "integrator: {type: velocity_verlet, dt: 0.01}\noutput: [{type: vtk, every: 5}]\nstop: {max_steps: 5}\n");
  const fs::path d2 = fresh_dir("vtk_disks");
  ASSERT_EQ(run(disks, d2).status, fracdem::RunStatus::Completed);
  EXPECT_FALSE(fs::exists(d2 / "polygons_000000000000.vtp"));
  const auto ds = datasets(d2);
  ASSERT_EQ(ds.size(), 4u);
  for (auto& d : ds) EXPECT_NE(std::get<1>(d), "polygons");
  auto particles = read_vtp(d2 / "particles_000000000005.vtp");
  EXPECT_EQ(particles->GetPointData()->GetArray("vertices"), nullptr) << "disk scenes keep their arrays as before";
  fs::remove_all(d1);
  fs::remove_all(d2);
}

}  // namespace
