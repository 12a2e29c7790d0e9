// VTK output for ParaView: particles_NNNNNN.vtp (vertices with id, radius,
// displacement, velocity, force, rotation), bonds_NNNNNN.vtp (lines with
// type, strain, force, broken) and, when the state has polygon particles,
// polygons_NNNNNN.vtp: one polygon cell per polygon particle, its world vertices
// (x, y) + R(θ) v at the frame's time, each polygon with points of its own (not
// shared with its neighbours), and the particle's values as cell data (id,
// radius, displacement, velocity, force, rotation, angular_velocity), so a
// Surface representation coloured by a cell array shows every polygon in one
// colour. The particles file keeps one vertex per particle, disks and polygons
// alike (the bonds use its points); with polygons it has the point array
// `vertices` (0 for a disk), so a Threshold picks the disks of a mixed scene.
// VTK XML, compressed binary, written with VTK's own writers. scene.pvd
// indexes them (parts numbered in the order particles, bonds, polygons, each
// named) and is rewritten atomically after every frame, so it is valid
// whenever the run stops.

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fracdem/output_file.hpp"
#include "fracdem/plugin.hpp"

namespace {

std::string frame_name(const char* stem, std::int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06lld.vtp", stem, static_cast<long long>(step));
  return buf;
}

// The legend of break_cause: the name and colour of every code, indexed by
// code (entry 0 and codes nobody declared are empty), as field data of the
// bond frame, so a frame opened alone says what its codes mean.
void add_break_cause_legend(const fracdem::World& w, vtkPolyData* bonds) {
  const auto& table = w.break_causes.table();
  vtkNew<vtkStringArray> names;
  names->SetName("break_cause_names");
  names->SetNumberOfValues(static_cast<vtkIdType>(table.size()));
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("break_cause_colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(table.size()));
  for (std::size_t c = 0; c < table.size(); ++c) {
    names->SetValue(static_cast<vtkIdType>(c), table[c].name);
    for (int k = 0; k < 3; ++k) colors->SetTypedComponent(static_cast<vtkIdType>(c), k, table[c].color[k]);
  }
  bonds->GetFieldData()->AddArray(names);
  bonds->GetFieldData()->AddArray(colors);
}

vtkNew<vtkDoubleArray> vec3(const char* name, std::size_t n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return a;
}

vtkNew<vtkDoubleArray> scalar(const char* name, std::size_t n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return a;
}

// The particle's values, one row per point (particles file) or per cell
// (polygons file): row q holds particle particle_of(q), in this array order.
template <class Map>
void add_particle_arrays(vtkDataSetAttributes* out, const fracdem::ParticleState& P, std::size_t rows,
                         Map&& particle_of) {
  vtkNew<vtkIdTypeArray> id;
  id->SetName("id");
  id->SetNumberOfTuples(static_cast<vtkIdType>(rows));
  auto radius = scalar("radius", rows), rotation = scalar("rotation", rows), omega = scalar("angular_velocity", rows);
  auto disp = vec3("displacement", rows), vel = vec3("velocity", rows), force = vec3("force", rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t p = particle_of(r);
    const vtkIdType q = static_cast<vtkIdType>(r);
    id->SetValue(q, static_cast<vtkIdType>(p));
    radius->SetValue(q, P.radius[p]);
    rotation->SetValue(q, P.has_rotations ? P.theta[p] - P.theta0[p] : 0.0);
    omega->SetValue(q, P.has_rotations ? P.omega[p] : 0.0);
    disp->SetTuple3(q, P.x[p] - P.x0[p], P.y[p] - P.y0[p], 0.0);
    vel->SetTuple3(q, P.vx[p], P.vy[p], 0.0);
    force->SetTuple3(q, P.fx[p], P.fy[p], 0.0);
  }
  out->AddArray(id);
  out->AddArray(radius);
  out->AddArray(disp);
  out->AddArray(vel);
  out->AddArray(force);
  out->AddArray(rotation);
  out->AddArray(omega);
}

class VtkOutput final : public fracdem::Output {
 public:
  explicit VtkOutput(const fracdem::Params& p)
      : every_(p.integer("every")), bonds_(p.boolean("bonds")), polygons_(p.boolean("polygons")),
        compression_(p.string("compression")) {}

  static void describe(fracdem::Schema& s) {
    s.integer("every").min(1).fallback(std::int64_t{1000}).doc("steps between VTK frames");
    s.boolean("bonds").fallback(true).doc("also write bonds_NNNNNN.vtp (lines with strain, force, broken)");
    s.boolean("polygons").fallback(true).doc(
        "when the scene has polygon particles, also write polygons_NNNNNN.vtp (their shapes as polygon cells)");
    // LZ4 writes a 20k-particle frame about 4x faster than zlib for files about 1.4x larger.
    s.string("compression").fallback(std::string("lz4")).choices({"lz4", "zlib", "none"}).doc(
        "compression of the binary data: lz4 (fast), zlib (smaller), none");
  }
  std::int64_t every() const override { return every_; }

  void check_resume(const fracdem::OutputContext& ctx) const override {
    for (const auto& f : frames_)
      for (const std::string* file : {&f.particles, &f.bonds, &f.polygons})
        if (!file->empty() && !std::filesystem::exists(ctx.out_dir + "/" + *file))
          throw fracdem::OutputError("cannot continue " + ctx.out_dir + "/scene.pvd: its frame " + *file +
                                     " is missing; restart into the output folder of the run that wrote the "
                                     "checkpoint (or a copy of it)");
  }

  void open(const fracdem::OutputContext& ctx) override {
    pvd_ = ctx.out_dir + "/scene.pvd";
    if (resume_) remove_unlisted_frames(ctx.out_dir);
    write_index();
  }

  // The frames listed so far; a restart lists exactly these again and removes
  // any frame written after the checkpoint (by the run that was cut short).
  void save(fracdem::CheckpointWriter& out) const override {
    std::vector<double> times;
    std::string files;
    for (const auto& f : frames_) {
      times.push_back(f.time);
      files += f.particles + "\n" + f.bonds + "\n" + f.polygons + "\n";
    }
    out.put("times", times);
    out.put_text("files", files);
  }
  void restore(const fracdem::CheckpointReader& in) override {
    std::vector<double> times;
    in.get("times", times);
    const std::string files = in.text("files");
    frames_.clear();
    std::size_t at = 0;
    auto next = [&] {
      const std::size_t e = files.find('\n', at);
      if (e == std::string::npos) throw fracdem::CheckpointError(in.file() + ": vtk: the frame list is cut short");
      std::string f = files.substr(at, e - at);
      at = e + 1;
      return f;
    };
    // Only names this output writes: a hand-edited list must not make a
    // restart remove or read files elsewhere ("../x").
    static const std::regex ours(R"((particles|bonds|polygons)_[0-9]+\.vtp)");
    for (double t : times) {
      Frame f{t, next(), next(), next()};
      for (const std::string* file : {&f.particles, &f.bonds, &f.polygons})
        if (!file->empty() && !std::regex_match(*file, ours))
          throw fracdem::CheckpointError(in.file() + ": vtk: '" + *file + "' is not a frame name this output writes");
      frames_.push_back(std::move(f));
    }
    resume_ = true;
  }

  void write(const fracdem::OutputContext& ctx) override {
    const auto& w = ctx.world;
    const auto& P = w.particles;
    const std::size_t n = P.n;

    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(static_cast<vtkIdType>(n));
    for (std::size_t p = 0; p < n; ++p) pts->SetPoint(static_cast<vtkIdType>(p), P.x[p], P.y[p], 0.0);

    vtkNew<vtkPolyData> particles;
    particles->SetPoints(pts);
    vtkNew<vtkCellArray> verts;
    for (std::size_t p = 0; p < n; ++p) {
      const vtkIdType id = static_cast<vtkIdType>(p);
      verts->InsertNextCell(1, &id);
    }
    particles->SetVerts(verts);
    auto* pd = particles->GetPointData();
    add_particle_arrays(pd, P, n, [](std::size_t q) { return q; });
    if (P.has_polygons) {
      vtkNew<vtkUnsignedIntArray> nv;
      nv->SetName("vertices");
      nv->SetNumberOfTuples(static_cast<vtkIdType>(n));
      for (std::size_t p = 0; p < n; ++p) nv->SetValue(static_cast<vtkIdType>(p), static_cast<unsigned>(P.vertex_count(p)));
      pd->AddArray(nv);
    }
    const std::string pfile = frame_name("particles", w.step);
    write_polydata(particles, ctx.out_dir + "/" + pfile);

    std::string bfile;
    if (bonds_) {
      std::size_t m = 0;
      for (auto& t : w.bonds) m += t.size();
      vtkNew<vtkPolyData> bonds;
      bonds->SetPoints(pts);
      vtkNew<vtkCellArray> lines;
      vtkNew<vtkIntArray> type;
      type->SetName("type");
      type->SetNumberOfTuples(static_cast<vtkIdType>(m));
      vtkNew<vtkUnsignedCharArray> broken;
      broken->SetName("broken");
      broken->SetNumberOfTuples(static_cast<vtkIdType>(m));
      auto strain = scalar("strain", m), axial = scalar("force", m);
      vtkNew<vtkUnsignedCharArray> cause;  // 0 intact, else the cause's code (fracdem/break_causes.hpp)
      cause->SetName("break_cause");
      cause->SetNumberOfTuples(static_cast<vtkIdType>(m));
      // Beam fields (zero for bonds without rotations): shear on j, end moments and rotations.
      auto shear = scalar("shear_force", m), mi = scalar("moment_i", m), mj = scalar("moment_j", m);
      auto phii = scalar("rotation_i", m), phij = scalar("rotation_j", m);
      vtkIdType c = 0;
      for (std::size_t t = 0; t < w.bonds.size(); ++t) {
        const auto& tab = w.bonds[t];
        for (std::size_t b = 0; b < tab.size(); ++b, ++c) {
          const vtkIdType ends[2] = {static_cast<vtkIdType>(tab.i[b]), static_cast<vtkIdType>(tab.j[b])};
          lines->InsertNextCell(2, ends);
          type->SetValue(c, static_cast<int>(t));
          broken->SetValue(c, tab.broken[b] != 0);
          cause->SetValue(c, tab.broken[b]);
          strain->SetValue(c, tab.strain[b]);
          axial->SetValue(c, tab.broken[b] ? 0.0 : tab.axial_force[b]);
          const bool rot = !tab.shear_force.empty();
          shear->SetValue(c, rot ? tab.shear_force[b] : 0.0);
          mi->SetValue(c, rot ? tab.ti[b] : 0.0);
          mj->SetValue(c, rot ? tab.tj[b] : 0.0);
          phii->SetValue(c, rot ? tab.phi_i[b] : 0.0);
          phij->SetValue(c, rot ? tab.phi_j[b] : 0.0);
        }
      }
      bonds->SetLines(lines);
      auto* cd = bonds->GetCellData();
      cd->AddArray(type);
      cd->AddArray(strain);
      cd->AddArray(axial);
      cd->AddArray(broken);
      cd->AddArray(cause);
      if (P.has_rotations)
        for (auto* a : {shear.GetPointer(), mi.GetPointer(), mj.GetPointer(), phii.GetPointer(), phij.GetPointer()})
          cd->AddArray(a);
      add_break_cause_legend(w, bonds);
      bfile = frame_name("bonds", w.step);
      write_polydata(bonds, ctx.out_dir + "/" + bfile);
    }
    std::string gfile;
    if (polygons_ && P.has_polygons && !P.vertex_x.empty()) {
      gfile = frame_name("polygons", w.step);
      write_polydata(polygons(P), ctx.out_dir + "/" + gfile);
    }
    frames_.push_back(Frame{w.time, pfile, bfile, gfile});
    try {
      write_index();
    } catch (...) {
      frames_.pop_back();  // listed only once scene.pvd lists it
      throw;
    }
  }

  // Nothing to write at the end: scene.pvd was rewritten after every frame
  // (and at open), so it lists exactly the frames there are.

 private:
  struct Frame {
    double time;
    std::string particles, bonds, polygons;
  };

  // The polygon particles as polygon cells at their current position and angle.
  static vtkSmartPointer<vtkPolyData> polygons(const fracdem::ParticleState& P) {
    std::vector<std::size_t> which;
    for (std::size_t p = 0; p < P.n; ++p)
      if (P.vertex_count(p) >= 3) which.push_back(p);
    const std::size_t m = which.size();
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(static_cast<vtkIdType>(P.vertex_x.size()));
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
      cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    pts->SetNumberOfPoints(next);
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(pts);
    pd->SetPolys(cells);
    add_particle_arrays(pd->GetCellData(), P, m, [&](std::size_t q) { return which[q]; });
    return pd;
  }

  // VTK writes the frame into memory and the kernel's file layer writes the
  // file (fracdem/output_file.hpp): on a full disk or an unwritable name VTK's
  // own file writer aborts the process, the file layer throws a clear error
  // and leaves no partial frame. Not synced: a frame lost in a power cut is
  // written again from the last checkpoint.
  void write_polydata(vtkPolyData* pd, const std::string& path) const {
    vtkNew<vtkXMLPolyDataWriter> wr;
    wr->WriteToOutputStringOn();
    wr->SetInputData(pd);
    wr->SetDataModeToBinary();
    if (compression_ == "lz4") wr->SetCompressorTypeToLZ4();
    else if (compression_ == "zlib") wr->SetCompressorTypeToZLib();
    else wr->SetCompressorTypeToNone();
    if (wr->Write() != 1) throw fracdem::OutputError("VTK could not encode the frame " + path);
    fracdem::write_file_atomic(path, wr->GetOutputString(), false);
  }

  void write_index() {
    std::string s =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    char buf[512];
    for (auto& f : frames_) {
      // Parts numbered without gaps, in the order particles, bonds, polygons.
      const std::pair<const char*, const std::string*> parts[] = {
          {"particles", &f.particles}, {"bonds", &f.bonds}, {"polygons", &f.polygons}};
      int part = 0;
      for (const auto& [name, file] : parts) {
        if (file->empty()) continue;
        std::snprintf(buf, sizeof buf, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"%d\" name=\"%s\" file=\"%s\"/>\n",
                      f.time, part++, name, file->c_str());
        s += buf;
      }
    }
    s += "  </Collection>\n</VTKFile>\n";
    fracdem::write_file_atomic(pvd_, s);
  }

  void remove_unlisted_frames(const std::string& dir) const {
    std::set<std::string> listed;
    for (const auto& f : frames_) listed.insert({f.particles, f.bonds, f.polygons});
    static const std::regex ours(R"((particles|bonds|polygons)_[0-9]+\.vtp)");
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (std::regex_match(name, ours) && !listed.count(name)) std::filesystem::remove(it->path(), ec);
    }
  }

  std::int64_t every_;
  bool resume_ = false;
  bool bonds_, polygons_;
  std::string compression_;
  std::string pvd_;
  std::vector<Frame> frames_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::output, "vtk", "1.2.0", VtkOutput,
               "VTK XML frames (particles, bonds, polygons) and a scene.pvd time series for ParaView")
