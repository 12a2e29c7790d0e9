#include "vtk_frames.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fracdem::vtk_frames {
namespace {

vtkIdType id(std::size_t k) { return static_cast<vtkIdType>(k); }

vtkNew<vtkDoubleArray> vec3(const char* name, std::size_t n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(id(n));
  return a;
}

vtkNew<vtkDoubleArray> scalar(const char* name, std::size_t n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(id(n));
  return a;
}

template <class Array>
vtkNew<Array> typed(const char* name, std::size_t n) {
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfTuples(id(n));
  return a;
}

void add_field_scalar(vtkPolyData* pd, const char* name, double v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, v);
  pd->GetFieldData()->AddArray(a);
}

void add_names(vtkPolyData* pd, const char* name, const std::vector<std::string>& names) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->SetNumberOfValues(id(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) a->SetValue(id(k), names[k]);
  pd->GetFieldData()->AddArray(a);
}

// The legend of break_cause: the name and colour of every code, indexed by
// code (entry 0 and codes nobody declared are empty), so a frame opened alone
// says what its codes mean.
void add_break_cause_legend(const World& w, vtkPolyData* pd) {
  const auto& table = w.break_causes.table();
  std::vector<std::string> names;
  for (const auto& c : table) names.push_back(c.name);
  add_names(pd, "break_cause_names", names);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("break_cause_colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(id(table.size()));
  for (std::size_t c = 0; c < table.size(); ++c)
    for (int k = 0; k < 3; ++k) colors->SetTypedComponent(id(c), k, table[c].color[k]);
  pd->GetFieldData()->AddArray(colors);
}

vtkNew<vtkCellArray> vertex_cells(std::size_t n) {
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(id(n), id(n));
  for (std::size_t p = 0; p < n; ++p) {
    const vtkIdType v = id(p);
    verts->InsertNextCell(1, &v);
  }
  return verts;
}

// The particle's values, one row per point (particles file) or per cell
// (polygons file): row q holds particle particle_of(q).
template <class Map>
void add_particle_arrays(vtkDataSetAttributes* out, const ParticleState& P, std::size_t rows, Map&& particle_of) {
  auto pid = typed<vtkIdTypeArray>("id", rows);
  auto radius = scalar("radius", rows);
  auto disp = vec3("displacement", rows), vel = vec3("velocity", rows), force = vec3("force", rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t p = particle_of(r);
    const vtkIdType q = id(r);
    pid->SetValue(q, id(p));
    radius->SetValue(q, P.radius[p]);
    disp->SetTuple3(q, P.x[p] - P.x0[p], P.y[p] - P.y0[p], 0.0);
    vel->SetTuple3(q, P.vx[p], P.vy[p], 0.0);
    force->SetTuple3(q, P.fx[p], P.fy[p], 0.0);
  }
  out->AddArray(pid);
  out->AddArray(radius);
  out->AddArray(disp);
  out->AddArray(vel);
  out->AddArray(force);
  if (!P.has_rotations) return;
  auto rotation = scalar("rotation", rows), omega = scalar("angular_velocity", rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t p = particle_of(r);
    rotation->SetValue(id(r), P.theta[p] - P.theta0[p]);
    omega->SetValue(id(r), P.omega[p]);
  }
  out->AddArray(rotation);
  out->AddArray(omega);
}

bool any_beam_columns(const World& w) {
  for (const auto& t : w.bonds)
    if (!t.shear_force.empty() && t.size() > 0) return true;
  return false;
}

}  // namespace

void add_clock(vtkPolyData* pd, const FrameClock& c) {
  add_field_scalar(pd, "TimeValue", c.time_value);
  add_field_scalar(pd, "time", c.time);
  vtkNew<vtkTypeInt64Array> step;
  step->SetName("step");
  step->SetNumberOfTuples(1);
  step->SetValue(0, c.step);
  pd->GetFieldData()->AddArray(step);
  if (c.load_step) {
    vtkNew<vtkTypeInt64Array> ls;
    ls->SetName("load_step");
    ls->SetNumberOfTuples(1);
    ls->SetValue(0, static_cast<std::int64_t>(*c.load_step));
    pd->GetFieldData()->AddArray(ls);
  }
  if (c.strain) add_field_scalar(pd, "strain", *c.strain);
}

vtkSmartPointer<vtkPoints> particle_points(const ParticleState& P) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(id(P.n));
  for (std::size_t p = 0; p < P.n; ++p) pts->SetPoint(id(p), P.x[p], P.y[p], 0.0);
  return pts;
}

vtkSmartPointer<vtkPolyData> particles(const World& w, vtkPoints* points) {
  const auto& P = w.particles;
  const std::size_t n = P.n;
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(vertex_cells(n));
  auto* out = pd->GetPointData();
  add_particle_arrays(out, P, n, [](std::size_t q) { return q; });

  auto coordination = typed<vtkUnsignedIntArray>("coordination", n);
  coordination->FillValue(0);
  for (const auto& t : w.bonds)
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) {
        coordination->SetValue(id(t.i[b]), coordination->GetValue(id(t.i[b])) + 1);
        coordination->SetValue(id(t.j[b]), coordination->GetValue(id(t.j[b])) + 1);
      }
  out->AddArray(coordination);

  auto group = typed<vtkUnsignedIntArray>("group", n);
  for (std::size_t p = 0; p < n; ++p) group->SetValue(id(p), P.group[p]);
  out->AddArray(group);
  for (std::size_t k = 0; k < w.group_names.size(); ++k) {
    const std::string name = "group_" + w.group_names[k];
    auto in = typed<vtkUnsignedCharArray>(name.c_str(), n);
    for (std::size_t p = 0; p < n; ++p) in->SetValue(id(p), (P.group[p] >> k) & 1u);
    out->AddArray(in);
  }
  if (P.has_polygons) {
    auto nv = typed<vtkUnsignedIntArray>("vertices", n);
    for (std::size_t p = 0; p < n; ++p) nv->SetValue(id(p), static_cast<unsigned>(P.vertex_count(p)));
    out->AddArray(nv);
  }
  return pd;
}

vtkSmartPointer<vtkPolyData> bonds(const World& w, vtkPoints* points, const std::vector<std::string>& law_names,
                                   bool with_broken) {
  std::size_t m = 0;
  for (const auto& t : w.bonds)
    for (std::size_t b = 0; b < t.size(); ++b) m += with_broken || !t.broken[b];
  const bool beams = any_beam_columns(w);
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(id(m), id(2 * m));
  auto eid = typed<vtkIdTypeArray>("id", m);
  auto law = typed<vtkIntArray>("bond_law", m);
  auto strain = scalar("strain", m), axial = scalar("axial_force", m);
  auto broken = typed<vtkUnsignedCharArray>("broken", with_broken ? m : 0);
  auto cause = typed<vtkUnsignedCharArray>("break_cause", with_broken ? m : 0);  // 0 intact, else the cause's code
  const std::size_t mb = beams ? m : 0;
  auto shear = scalar("shear_force", mb), mi = scalar("moment_i", mb), mj = scalar("moment_j", mb);
  auto phii = scalar("rotation_i", mb), phij = scalar("rotation_j", mb);
  vtkIdType c = 0;
  for (std::size_t t = 0; t < w.bonds.size(); ++t) {
    const auto& tab = w.bonds[t];
    const bool rot = !tab.shear_force.empty();
    for (std::size_t b = 0; b < tab.size(); ++b) {
      if (!with_broken && tab.broken[b]) continue;
      const vtkIdType ends[2] = {id(tab.i[b]), id(tab.j[b])};
      lines->InsertNextCell(2, ends);
      eid->SetValue(c, static_cast<vtkIdType>(tab.id[b]));
      law->SetValue(c, static_cast<int>(t));
      strain->SetValue(c, tab.strain[b]);
      // A broken bond carries no force (its last value is the one at the break: see the breaks part).
      axial->SetValue(c, tab.broken[b] ? 0.0 : tab.axial_force[b]);
      if (with_broken) {
        broken->SetValue(c, tab.broken[b] != 0);
        cause->SetValue(c, tab.broken[b]);
      }
      if (beams) {
        shear->SetValue(c, rot ? tab.shear_force[b] : 0.0);
        mi->SetValue(c, rot ? tab.ti[b] : 0.0);
        mj->SetValue(c, rot ? tab.tj[b] : 0.0);
        phii->SetValue(c, rot ? tab.phi_i[b] : 0.0);
        phij->SetValue(c, rot ? tab.phi_j[b] : 0.0);
      }
      ++c;
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(lines);
  auto* cd = pd->GetCellData();
  cd->AddArray(eid);
  cd->AddArray(law);
  cd->AddArray(strain);
  cd->AddArray(axial);
  if (with_broken) {
    cd->AddArray(broken);
    cd->AddArray(cause);
    add_break_cause_legend(w, pd);
  }
  if (beams)
    for (auto* a : {shear.GetPointer(), mi.GetPointer(), mj.GetPointer(), phii.GetPointer(), phij.GetPointer()})
      cd->AddArray(a);
  add_names(pd, "bond_law_names", law_names);
  return pd;
}

vtkSmartPointer<vtkPolyData> polygons(const ParticleState& P) {
  std::vector<std::size_t> which;
  for (std::size_t p = 0; p < P.n; ++p)
    if (P.vertex_count(p) >= 3) which.push_back(p);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(id(P.vertex_x.size()));
  vtkNew<vtkCellArray> cells;
  std::vector<vtkIdType> ids;
  vtkIdType next = 0;
  for (std::size_t p : which) {
    const double th = P.has_rotations ? P.theta[p] : 0.0, c = std::cos(th), s = std::sin(th);
    ids.clear();
    for (std::uint32_t k = P.vertex_offset[p]; k < P.vertex_offset[p + 1]; ++k) {
      const double vx = P.vertex_x[k], vy = P.vertex_y[k];
      pts->SetPoint(next, P.x[p] + c * vx - s * vy, P.y[p] + s * vx + c * vy, 0.0);
      ids.push_back(next++);
    }
    cells->InsertNextCell(id(ids.size()), ids.data());
  }
  pts->SetNumberOfPoints(next);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  add_particle_arrays(pd->GetCellData(), P, which.size(), [&](std::size_t q) { return which[q]; });
  return pd;
}

vtkSmartPointer<vtkPolyData> breaks(const World& w, const std::vector<std::string>& law_names) {
  const auto& br = w.breaks;
  const std::size_t n = br.size();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(id(n));
  auto eid = typed<vtkIdTypeArray>("id", n);
  auto step = typed<vtkTypeInt64Array>("step", n);
  auto time = scalar("time", n), strain = scalar("strain", n);
  auto cause = typed<vtkUnsignedCharArray>("break_cause", n);
  auto law = typed<vtkIntArray>("bond_law", n);
  auto bond_strain = scalar("bond_strain", n), force = scalar("axial_force", n);
  for (std::size_t k = 0; k < n; ++k) {
    const BreakEvent& e = br[k];
    const vtkIdType q = id(k);
    pts->SetPoint(q, e.x, e.y, 0.0);
    eid->SetValue(q, static_cast<vtkIdType>(e.element));
    step->SetValue(q, e.step);
    time->SetValue(q, e.time);
    strain->SetValue(q, e.strain);
    cause->SetValue(q, static_cast<unsigned char>(e.cause));
    law->SetValue(q, static_cast<int>(e.table));
    bond_strain->SetValue(q, e.bond_strain);
    force->SetValue(q, e.bond_force);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetVerts(vertex_cells(n));
  auto* out = pd->GetPointData();
  out->AddArray(eid);
  out->AddArray(step);
  out->AddArray(time);
  out->AddArray(strain);
  out->AddArray(cause);
  out->AddArray(law);
  out->AddArray(bond_strain);
  out->AddArray(force);
  add_break_cause_legend(w, pd);
  add_names(pd, "bond_law_names", law_names);
  return pd;
}

vtkSmartPointer<vtkPolyData> walls(const std::vector<const Wall*>& walls, double t, const Box2& view) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  std::vector<int> index;
  std::vector<Vec2> force;
  std::vector<vtkIdType> ids;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::vector<Vec2> line = walls[k]->outline(t, view);
    if (line.size() < 2) continue;
    ids.clear();
    for (const Vec2& v : line) ids.push_back(pts->InsertNextPoint(v.x, v.y, 0.0));
    lines->InsertNextCell(id(ids.size()), ids.data());
    index.push_back(static_cast<int>(k));
    force.push_back(walls[k]->force());
  }
  auto wall = typed<vtkIntArray>("wall", index.size());
  auto f = vec3("force", index.size());
  for (std::size_t c = 0; c < index.size(); ++c) {
    wall->SetValue(id(c), index[c]);
    f->SetTuple3(id(c), force[c].x, force[c].y, 0.0);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetLines(lines);
  pd->GetCellData()->AddArray(wall);
  pd->GetCellData()->AddArray(f);
  return pd;
}

Box2 view_box(const ParticleState& P) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Box2 b{{inf, inf}, {-inf, -inf}};
  for (std::size_t p = 0; p < P.n; ++p) {
    const double r = P.radius[p];
    if (!std::isfinite(P.x[p]) || !std::isfinite(P.y[p])) continue;
    b.lo.x = std::min(b.lo.x, P.x[p] - r), b.lo.y = std::min(b.lo.y, P.y[p] - r);
    b.hi.x = std::max(b.hi.x, P.x[p] + r), b.hi.y = std::max(b.hi.y, P.y[p] + r);
  }
  if (!(b.lo.x <= b.hi.x)) return Box2{{-1, -1}, {1, 1}};  // no particle: a unit view
  const double margin = 0.1 * std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, 1e-12});
  b.lo.x -= margin, b.lo.y -= margin, b.hi.x += margin, b.hi.y += margin;
  return b;
}

}  // namespace fracdem::vtk_frames
