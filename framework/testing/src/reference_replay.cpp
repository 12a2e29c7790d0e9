// Replays of a reference case through the public driver API
// (fracdem/testing/reference.hpp): build the scene with the loader and plugins
// a run uses, perturb it, step it, record what the reference compares.
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fracdem/testing/reference.hpp"

namespace fracdem::testing {

namespace fs = std::filesystem;

namespace {

template <class T>
std::vector<double> as_doubles(const std::vector<T>& v) {
  return std::vector<double>(v.begin(), v.end());
}

void record_forces(Frame& f, const Session& s) {
  const World& w = s.world();
  const auto& P = w.particles;
  const Observables o = s.observables();
  f.add("E_pot", o.get("potential_energy"));
  f.add("E_kin", o.get("kinetic_energy"));
  f.add("fx", P.fx);
  f.add("fy", P.fy);
  if (P.has_rotations) f.add("torque", P.torque);
  for (std::size_t t = 0; t < w.bonds.size(); ++t) {
    const auto& T = w.bonds[t];
    const std::string pre = "bonds" + std::to_string(t) + "." + T.law + ".";
    f.add(pre + "strain", T.strain);
    f.add(pre + "axial_force", T.axial_force);
    if (!T.shear_force.empty()) {
      f.add(pre + "shear_force", T.shear_force);
      f.add(pre + "ti", T.ti);
      f.add(pre + "tj", T.tj);
    }
    f.add(pre + "broken", as_doubles(T.broken));
  }
  // Touching pairs only: the candidate list also holds pairs within the
  // broad phase's margin, which depends on the neighbour schedule, not physics.
  const auto& C = w.contacts;
  std::vector<double> ci, cj, overlap, fn;
  for (std::size_t k = 0; k < C.i.size(); ++k)
    if (k < C.overlap.size() && C.overlap[k] > 0)
      ci.push_back(C.i[k]), cj.push_back(C.j[k]), overlap.push_back(C.overlap[k]), fn.push_back(C.normal_force[k]);
  f.add("contacts.i", ci);
  f.add("contacts.j", cj);
  f.add("contacts.overlap", overlap);
  f.add("contacts.normal_force", fn);
  for (std::size_t k = 0; k < o.names.size(); ++k) f.add("obs." + o.names[k], o.values[k]);
}

Frame record_state(const std::string& name, const Session& s, bool with_motion) {
  const World& w = s.world();
  const auto& P = w.particles;
  Frame f{name, {}};
  f.add("step", static_cast<double>(w.step));
  f.add("time", w.time);
  f.add("dt", w.dt);
  if (with_motion) {
    f.add("x", P.x);
    f.add("y", P.y);
    f.add("vx", P.vx);
    f.add("vy", P.vy);
    if (P.has_rotations) f.add("theta", P.theta), f.add("omega", P.omega);
    std::vector<double> el, cause, step;
    for (const auto& e : w.breaks)
      el.push_back(static_cast<double>(e.element)), cause.push_back(static_cast<double>(e.cause)),
          step.push_back(static_cast<double>(e.step));
    f.add("breaks.element", el);
    f.add("breaks.cause", cause);
    f.add("breaks.step", step);
  }
  record_forces(f, s);
  return f;
}

// FNV-1a: text cells of a CSV file as one exact number.
double checksum(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char ch : s) h = (h ^ ch) * 16777619u;
  return static_cast<double>(h);
}

void record_csv(Frame& f, const fs::path& file, const std::string& label) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells(1);
    for (char ch : line) {
      if (ch == ',') cells.emplace_back();
      else cells.back().push_back(ch);
    }
    if (header) {
      names = cells;
      cols.resize(names.size());
      header = false;
      continue;
    }
    for (std::size_t k = 0; k < cells.size() && k < cols.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(cells[k].c_str(), &end);
      cols[k].push_back(!cells[k].empty() && *end == '\0' ? v : checksum(cells[k]));
    }
  }
  for (std::size_t k = 0; k < names.size(); ++k) f.add(label + ":" + names[k], cols[k]);
}

void record_vtp(Frame& f, const fs::path& file, const std::string& label) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(file.string().c_str());
  r->Update();
  vtkPolyData* g = r->GetOutput();
  std::vector<double> pts;
  for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p) {
    double xyz[3];
    g->GetPoint(p, xyz);
    pts.insert(pts.end(), xyz, xyz + 3);
  }
  f.add(label + ":points", pts);
  f.add(label + ":cells", static_cast<double>(g->GetNumberOfCells()));
  for (auto [kind, data] : {std::pair{"point", static_cast<vtkFieldData*>(g->GetPointData())},
                            std::pair{"cell", static_cast<vtkFieldData*>(g->GetCellData())}}) {
    for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
      vtkDataArray* arr = data->GetArray(a);
      if (!arr) continue;
      std::vector<double> v;
      for (vtkIdType t = 0; t < arr->GetNumberOfTuples(); ++t)
        for (int c = 0; c < arr->GetNumberOfComponents(); ++c) v.push_back(arr->GetComponent(t, c));
      f.add(label + ":" + kind + "." + arr->GetName(), v);
    }
  }
}

// The .pvd index: the time and file of every frame, in order.
void record_pvd(Frame& f, const fs::path& file, const std::string& label) {
  std::ifstream in(file);
  std::string line;
  std::vector<double> times, names;
  while (std::getline(in, line)) {
    const auto ts = line.find("timestep=\"");
    const auto fl = line.find("file=\"");
    if (ts == std::string::npos || fl == std::string::npos) continue;
    times.push_back(std::strtod(line.c_str() + ts + 10, nullptr));
    names.push_back(checksum(line.substr(fl + 6, line.find('"', fl + 6) - fl - 6)));
  }
  f.add(label + ":timestep", times);
  f.add(label + ":file", names);
}

}  // namespace

std::vector<Frame> replay_dynamics(const Case& c, int threads) {
  Threads scope(threads);
  Session s = session(c.scene);
  perturb(s, c.perturb);
  s.prepare();
  std::vector<Frame> frames;
  frames.push_back(record_state("step0", s, false));
  s.step(c.steps);
  frames.push_back(record_state("after", s, true));
  return frames;
}

std::vector<Frame> replay_dynamics_restarted(const Case& c) {
  Threads scope(1);
  const int first = c.steps / 2;
  const CheckedScene scene = load(c.scene);
  TemporaryFolder folder("fracdem_reference_" + c.name);
  const std::string file = folder / "checkpoint.fdc";
  {
    Session a(scene);
    perturb(a, c.perturb);
    a.prepare();
    a.step(first);
    a.write_checkpoint(file);
  }
  // A fresh session of the scene, unperturbed: the checkpoint alone must carry the state.
  Session b(scene);
  b.restore(read_checkpoint(file));
  b.step(c.steps - first);
  return {record_state("after", b, true)};
}

std::vector<Frame> replay_generator(const Case& c, int threads) {
  Threads scope(threads);
  const Session s = session(c.scene);
  const World& w = s.world();
  const auto& P = w.particles;
  Frame f{"built", {}};
  f.add("x", P.x);
  f.add("y", P.y);
  f.add("mass", P.mass);
  f.add("radius", P.radius);
  f.add("group", as_doubles(P.group));
  if (P.has_rotations) f.add("inertia", P.inertia);
  if (P.has_polygons) {
    f.add("vertex_offset", as_doubles(P.vertex_offset));
    f.add("vertex_x", P.vertex_x);
    f.add("vertex_y", P.vertex_y);
  }
  for (std::size_t t = 0; t < w.bonds.size(); ++t) {
    const auto& T = w.bonds[t];
    const std::string pre = "bonds" + std::to_string(t) + "." + T.family + ".";
    f.add(pre + "i", as_doubles(T.i));
    f.add(pre + "j", as_doubles(T.j));
    f.add(pre + "id", as_doubles(T.id));
    f.add(pre + "rest_length", T.rest_length);
    if (!T.width.empty()) f.add(pre + "width", T.width);
    if (!T.inclination.empty()) f.add(pre + "inclination", T.inclination);
  }
  f.add("section_x", w.section_x);
  f.add("section_y", w.section_y);
  return {f};
}

std::vector<Frame> replay_output(const Case& c, int threads) {
  Threads scope(threads);
  Session s = session(c.scene);
  TemporaryFolder folder("fracdem_reference_" + c.name);
  RunSettings settings;
  settings.out_dir = folder.path();
  settings.threads = threads;
  settings.quiet = true;
  const RunResult r = s.run(settings);
  if (r.status == RunStatus::Failed) throw std::runtime_error("the run failed: " + r.stop_reason);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  Frame f{"files", {}};
  for (const auto& file : files) {
    const std::string label = file.filename().string(), ext = file.extension().string();
    if (ext == ".csv") record_csv(f, file, label);
    else if (ext == ".vtp") record_vtp(f, file, label);
    else if (ext == ".pvd") record_pvd(f, file, label);
    // run.json and the like carry wall times and paths: not physics, not compared.
  }
  return {f};
}

std::vector<Frame> replay(const Case& c, int threads) {
  switch (c.kind) {
    case ReplayKind::generator: return replay_generator(c, threads);
    case ReplayKind::output: return replay_output(c, threads);
    case ReplayKind::dynamics: break;
  }
  return replay_dynamics(c, threads);
}

}  // namespace fracdem::testing
