// What plugins from outside the tree declare reaches the user:
//   - a fracture law's own break cause: the name reaches breaks.csv and the VTK
//     bond frame (code in break_cause, the name at that code in the field data
//     break_cause_names), where the kernel's closed list once wrote "other";
//   - a bond law that keeps history but saves nothing: a warning before the
//     run that a restart will not continue the same.
#include <gtest/gtest.h>

#include <vtkAbstractArray.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

#include "harness.hpp"

namespace fs = std::filesystem;

TEST(PluginDeclarations, AnOutOfTreeLawsOwnCauseReachesBreaksCsvAndVtk) {
  const fs::path dir = fs::path(testing::TempDir()) / "break_causes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << "fracdem: 1\nseed: 3\nplugin_path: " FIXTURE_DIR_D "\n"
      "model: {type: triangular_lattice, nx: 8, ny: 4, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
      "bonds: [{type: central_spring, k: 1.0}]\n"
      "fracture: [{type: fuse, strain: 0.01}]\n"
      "integrator: {type: velocity_verlet, dt: 0.1}\n"
      "loading:\n"
      "  - {type: velocity, group: {x_below: 0.25}, v: [-0.01, 0], dofs: x}\n"
      "  - {type: velocity, group: {x_above: 7.25}, v: [0.01, 0], dofs: x}\n"
      "output: [{type: csv, every: 10}, {type: vtk, every: 200}]\n"
      "stop: {max_steps: 200}\n";
  int status = 0;
  const std::string log = fracdem::test::run_command(fracdem::test::fracdem_binary() + " run " +
                                                         (dir / "scene.yaml").string() + " --quiet --out " +
                                                         (dir / "out").string() + " 2>&1",
                                                     status);
  ASSERT_EQ(status, 0) << log;
  const std::string breaks = fracdem::test::read_file(dir / "out" / "breaks.csv");
  ASSERT_NE(breaks.find(",fuse\n"), std::string::npos) << breaks;
  EXPECT_EQ(breaks.find(",other\n"), std::string::npos) << breaks;

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir / "out" / "breaks_000000000200.vtp").c_str());
  reader->Update();
  vtkPolyData* frame = reader->GetOutput();
  auto* names = vtkStringArray::SafeDownCast(frame->GetFieldData()->GetAbstractArray("break_cause_names"));
  ASSERT_NE(names, nullptr);
  vtkDataArray* codes = frame->GetPointData()->GetArray("break_cause");  // the breaks part: one point per break
  ASSERT_NE(codes, nullptr);
  int fuses = 0;
  for (vtkIdType c = 0; c < codes->GetNumberOfTuples(); ++c) {
    const auto code = static_cast<vtkIdType>(codes->GetTuple1(c));
    if (code == 0) continue;
    ASSERT_LT(code, names->GetNumberOfValues());
    EXPECT_EQ(names->GetValue(code), "fuse");
    ++fuses;
  }
  EXPECT_GT(fuses, 0);
  EXPECT_NE(frame->GetFieldData()->GetAbstractArray("break_cause_colors"), nullptr);
}

TEST(PluginDeclarations, HistoryWithoutSaveIsWarnedBeforeTheRun) {
  const fs::path dir = fs::path(testing::TempDir()) / "forgetful";
  fs::create_directories(dir);
  const std::string scene = "fracdem: 1\nplugin_path: " FIXTURE_DIR_D "\n"
      "model: {type: triangular_lattice, nx: 4, ny: 2, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
      "bonds: [{type: forgetful, k: 1.0}]\n"
      "integrator: {type: velocity_verlet, dt: 0.1}\nstop: {max_steps: 2}\n";
  std::ofstream(dir / "scene.yaml") << scene;
  int status = 0;
  const std::string log = fracdem::test::run_command(
      fracdem::test::fracdem_binary() + " run " + (dir / "scene.yaml").string() + " --dry-run 2>&1", status);
  EXPECT_EQ(status, 0) << log;
  EXPECT_NE(log.find("scene.yaml:4:9: warning: bonds[0]: bond law 'forgetful' keeps history (has_history) but saves "
                     "nothing in a checkpoint"),
            std::string::npos)
      << log;
  // A law that saves its history is not warned about.
  std::ofstream(dir / "fine.yaml") << std::string(scene).replace(scene.find("forgetful"), 9, "central_spring");
  const std::string fine = fracdem::test::run_command(
      fracdem::test::fracdem_binary() + " run " + (dir / "fine.yaml").string() + " --dry-run 2>&1", status);
  EXPECT_EQ(fine.find("saves nothing"), std::string::npos) << fine;
}
