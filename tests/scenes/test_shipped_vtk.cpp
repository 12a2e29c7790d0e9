// Every shipped scene, run for a few frames with VTK output (broken bonds
// drawn, so every array the output can write appears), writes frames that
// ParaView reads without complaint: every file reads back with VTK's XML
// reader; no array name has two component counts across the parts of a run
// (ParaView warns "mismatching in number of components" and drops the array);
// every file carries FieldData TimeValue equal to its scene.pvd time, and
// step; frame names have one width; and where the time step is fixed the
// times are step × Δt exactly (the clock multiplies, it does not sum).

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::fracdem_binary;
using fracdem::test::read_file;
using fracdem::test::run_command;
using fracdem::test::source_dir;

namespace {

struct Listed {
  double time;
  std::string name, file;
};

std::vector<Listed> pvd_entries(const fs::path& pvd) {
  const std::string text = read_file(pvd);
  std::vector<Listed> out;
  const std::regex ds(R"re(timestep="([^"]+)" group="" part="[0-9]+" name="([a-z]+)" file="([^"]+)")re");
  for (std::sregex_iterator it(text.begin(), text.end(), ds), end; it != end; ++it)
    out.push_back({std::stod((*it)[1]), (*it)[2], (*it)[3]});
  return out;
}

// A few frames of the scene, whatever it is: dynamic runs a few hundred
// steps, quasi-static ones three load steps.
std::string short_run_options(const YAML::Node& scene) {
  std::string o = " --set 'output=[{type: vtk, every: %E, broken_bonds: true}, {type: csv, every: 1}]'";
  std::string every = "100";
  if (scene["quasi_static"]) {
    const double step = scene["quasi_static"]["strain_step"].as<double>();
    o += " --set quasi_static.max_strain=" + std::to_string(3.5 * step) + " --set stop.max_steps=20000";
    every = "1";
  } else {
    o += " --set stop.max_steps=300";
  }
  o.replace(o.find("%E"), 2, every);
  return o;
}

class ShippedSceneVtk : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedSceneVtk, FramesReadBackWithOneShapePerArrayAndExactTimes) {
  const std::string name = GetParam();
  const fs::path scene_file = fs::path(source_dir()) / "scenes" / (name + ".yaml");
  const YAML::Node scene = YAML::LoadFile(scene_file.string());
  const fs::path out = fs::temp_directory_path() / ("fracdem_test_vtk_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  int status = -1;
  const std::string log = run_command(fracdem_binary() + " run " + scene_file.string() + " --quiet --out " +
                                          out.string() + short_run_options(scene),
                                      status);
  ASSERT_EQ(status, 0) << log;

  const auto listed = pvd_entries(out / "scene.pvd");
  std::set<double> times;
  for (const auto& l : listed) times.insert(l.time);
  ASSERT_GE(times.size(), 2u) << name << ": at least two frames";

  // dt is fixed unless the integrator adapts it (gear5 with a tolerance).
  const YAML::Node resolved = YAML::LoadFile((out / "scene.resolved.yaml").string());
  const YAML::Node integ = resolved["integrator"];
  const bool fixed_dt = !scene["quasi_static"] && integ["type"].as<std::string>() != "gear5";
  const double dt = integ["dt"] ? integ["dt"].as<double>() : 0.0;

  std::map<std::string, std::set<int>> components;  // array name -> component counts seen
  std::set<std::size_t> widths;
  const std::regex frame_name("[a-z]+_([0-9]+)\\.vtp");
  for (const auto& l : listed) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(l.file, m, frame_name)) << l.file;
    widths.insert(m[1].length());
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName((out / l.file).string().c_str());
    r->Update();
    ASSERT_EQ(r->GetErrorCode(), 0u) << l.file;
    vtkPolyData* pd = r->GetOutput();
    ASSERT_NE(pd, nullptr) << l.file;
    if (l.name != "breaks") {
      EXPECT_GT(pd->GetNumberOfPoints(), 0) << l.file;
    }
    vtkFieldData* fd = pd->GetFieldData();
    vtkDataArray* tv = fd->GetArray("TimeValue");
    vtkDataArray* step = fd->GetArray("step");
    vtkDataArray* time = fd->GetArray("time");
    ASSERT_TRUE(tv && step && time) << l.file << ": FieldData TimeValue, step, time";
    EXPECT_EQ(tv->GetTuple1(0), l.time) << l.file << ": TimeValue equals the scene.pvd time";
    EXPECT_EQ(static_cast<long long>(step->GetTuple1(0)), std::stoll(m[1])) << l.file;
    if (scene["quasi_static"]) {
      EXPECT_NE(fd->GetArray("load_step"), nullptr) << l.file;
    }
    if (fixed_dt) {
      // Exactly one product: not a running sum that drifts in the last digits.
      EXPECT_EQ(time->GetTuple1(0), static_cast<double>(std::stoll(m[1])) * dt) << l.file;
      EXPECT_EQ(l.time, time->GetTuple1(0)) << l.file << ": a dynamic run's time axis is the time";
    }
    for (vtkDataSetAttributes* attrs : {static_cast<vtkDataSetAttributes*>(pd->GetPointData()),
                                        static_cast<vtkDataSetAttributes*>(pd->GetCellData())})
      for (int k = 0; k < attrs->GetNumberOfArrays(); ++k)
        if (vtkAbstractArray* a = attrs->GetAbstractArray(k)) components[a->GetName()].insert(a->GetNumberOfComponents());
  }
  EXPECT_EQ(widths.size(), 1u) << name << ": frame names of one width";
  for (const auto& [array, counts] : components)
    EXPECT_EQ(counts.size(), 1u) << name << ": array '" << array << "' has " << counts.size() << " component counts";
  // The parts a scene has appear in every frame (ParaView follows a part by its index).
  std::map<std::string, std::size_t> per_part;
  for (const auto& l : listed) ++per_part[l.name];
  for (const auto& [part, n] : per_part) EXPECT_EQ(n, times.size()) << name << ": part " << part;
  if (resolved["walls"] && resolved["walls"].size() > 0) {
    EXPECT_TRUE(per_part.count("walls")) << name;
  }
  fs::remove_all(out);
}

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(source_dir()) / "scenes"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSceneVtk, ::testing::ValuesIn(shipped_scenes()),
                         [](const auto& info) { return info.param; });

}  // namespace
