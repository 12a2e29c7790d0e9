#pragma once
// The check every reliability test makes of a run folder it disturbed:
// CSV rows whole and of the header's width, every frame scene.pvd lists
// present and readable by VTK, and no temporary file left behind.

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "run_files.hpp"

namespace fracdem::test {

// Readable outputs: CSV rows whole and of the header's width, every frame the
// .pvd lists present and readable by VTK.
inline void expect_readable_outputs(const fs::path& out, const std::string& what, bool killed = false) {
  for (const char* csv : {"observables.csv", "breaks.csv"}) {
    if (!fs::exists(out / csv)) continue;
    const std::string text = read_bytes(out / csv);
    if (text.empty()) continue;
    EXPECT_EQ(text.back(), '\n') << what << ": " << csv << " ends in the middle of a row";
    std::size_t width = 0, line = 0, at = 0;
    while (at < text.size()) {
      const std::size_t e = text.find('\n', at);
      const std::string row = text.substr(at, e - at);
      const std::size_t fields = 1 + std::count(row.begin(), row.end(), ',');
      if (line == 0) width = fields;
      else EXPECT_EQ(fields, width) << what << ": " << csv << " row " << line << " is cut";
      ++line;
      at = e == std::string::npos ? text.size() : e + 1;
    }
  }
  // A failed write removes its temporary file; only a kill can leave one (the restart removes it).
  if (!killed) {
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      EXPECT_NE(e.path().extension(), ".tmp") << what << ": " << e.path() << " left behind";
    }
  }
  if (!fs::exists(out / "scene.pvd")) return;
  const std::string pvd = read_bytes(out / "scene.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << what << ": scene.pvd is cut";
  for (std::size_t at = pvd.find("file=\""); at != std::string::npos; at = pvd.find("file=\"", at + 1)) {
    const std::string f = pvd.substr(at + 6, pvd.find('"', at + 6) - at - 6);
    ASSERT_TRUE(fs::exists(out / f)) << what << ": scene.pvd lists " << f << ", which is missing";
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName((out / f).string().c_str());
    r->Update();
    // A breaks part is empty until something breaks; every part carries its clock.
    if (f.rfind("breaks_", 0) != 0) {
      EXPECT_GT(r->GetOutput()->GetNumberOfPoints(), 0) << what << ": " << f << " does not read back";
    }
    EXPECT_NE(r->GetOutput()->GetFieldData()->GetArray("TimeValue"), nullptr) << what << ": " << f << " does not read back";
  }
}


}  // namespace fracdem::test
