// VTK output for ParaView: one frame every `every` steps (load steps in a
// quasi-static run), each frame up to five VTK XML PolyData files, compressed
// binary, and scene.pvd indexing them as the parts particles, bonds,
// polygons, breaks and walls of one time step (vtk_frames.hpp says what each
// holds; docs/paraview.md lists every array).
//
// Every file of a frame carries FieldData TimeValue, time and step (and
// load_step, strain), so a file opened alone knows its time. The .pvd time
// axis is the time, or in a quasi-static run by default the magnitude of the
// applied strain, so scrubbing through a stress–strain test is natural.
// Frame names have one width for the whole run (12 digits, as checkpoints),
// so they sort by step.
//
// scene.pvd stays a whole document after every frame: the frame's lines are
// written in place of the closing tags, which follow them again (the file
// layer puts the old tags back if that write fails). It is synced at every
// checkpoint and at the end, not after every frame: a power cut may lose the
// index lines after the last checkpoint, which the restart writes again.

#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fracdem/output_file.hpp"
#include "fracdem/plugin.hpp"
#include "vtk_frames.hpp"

namespace {

namespace frames = fracdem::vtk_frames;

// The parts of a frame, in their order in scene.pvd.
constexpr int kParts = 5;
const char* const kPartNames[kParts] = {"particles", "bonds", "polygons", "breaks", "walls"};
enum Part { kParticles, kBonds, kPolygons, kBreaks, kWalls };

constexpr const char* kPvdHead =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "  <Collection>\n";
constexpr const char* kPvdTail = "  </Collection>\n</VTKFile>\n";

std::string frame_name(const char* stem, std::int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%012lld.vtp", stem, static_cast<long long>(step));
  return buf;
}

// The names this output writes (of any width: runs before the fixed width
// wrote six digits or more): a hand-edited checkpoint must not make a restart
// remove or read files elsewhere ("../x").
const std::regex& frame_pattern() {
  static const std::regex ours(R"((particles|bonds|polygons|breaks|walls)_[0-9]+\.vtp)");
  return ours;
}

class VtkOutput final : public fracdem::Output {
 public:
  explicit VtkOutput(const fracdem::Params& p)
      : every_(p.integer("every")), bonds_(p.boolean("bonds")), broken_bonds_(p.boolean("broken_bonds")),
        polygons_(p.boolean("polygons")), breaks_(p.boolean("breaks")), walls_(p.boolean("walls")),
        compression_(p.string("compression")), time_axis_(p.string("time_axis")), where_(p.where()) {}

  static void describe(fracdem::Schema& s) {
    s.integer("every").min(1).fallback(std::int64_t{1000}).doc(
        "steps between VTK frames (load steps in a quasi-static run)");
    s.boolean("bonds").fallback(true).doc("also write bonds_N.vtp: the bonds as lines with strain, axial_force");
    s.boolean("broken_bonds").fallback(false).doc(
        "also draw broken bonds in bonds_N.vtp (with the arrays broken and break_cause); by default only intact "
        "bonds are drawn, since broken ones stretch between fragments and hide them");
    s.boolean("polygons").fallback(true).doc(
        "when the scene has polygon particles, also write polygons_N.vtp (their shapes as polygon cells)");
    s.boolean("breaks").fallback(true).doc(
        "when the scene has bonds, also write breaks_N.vtp: every break so far as a point where it happened, "
        "with its step, time, strain, cause, bond law and the element's strain and force at the break");
    s.boolean("walls").fallback(true).doc("when the scene has walls, also write walls_N.vtp: their surfaces as lines");
    // LZ4 writes a 20k-particle frame about 4x faster than zlib for files about 1.4x larger.
    s.string("compression").fallback(std::string("lz4")).choices({"lz4", "zlib", "none"}).doc(
        "compression of the binary data: lz4 (fast), zlib (smaller), none");
    s.string("time_axis").fallback(std::string("auto")).choices({"auto", "time", "strain", "load_step"}).doc(
        "the time of the frames in scene.pvd (and their TimeValue): time; strain (the magnitude of the applied "
        "strain) or load_step (quasi-static runs only); auto: strain in a quasi-static run, else time");
  }
  std::int64_t every() const override { return every_; }

  void check_resume(const fracdem::OutputContext& ctx) const override {
    for (const auto& f : frames_)
      for (const std::string& file : f.files)
        if (!file.empty() && !std::filesystem::exists(ctx.out_dir + "/" + file))
          throw fracdem::OutputError("cannot continue " + ctx.out_dir + "/scene.pvd: its frame " + file +
                                     " is missing; restart into the output folder of the run that wrote the "
                                     "checkpoint (or a copy of it)");
  }

  void open(const fracdem::OutputContext& ctx) override {
    pvd_ = ctx.out_dir + "/scene.pvd";
    if (resume_) remove_unlisted_frames(ctx.out_dir);
    std::string index = kPvdHead;
    for (const auto& f : frames_) index += index_lines(f);
    index += kPvdTail;
    fracdem::write_file_atomic(pvd_, index);
    pvd_file_.open(pvd_, static_cast<long long>(index.size()));
  }

  // The frames listed so far; a restart lists exactly these again and removes
  // any frame written after the checkpoint (by the run that was cut short).
  void save(fracdem::CheckpointWriter& out) const override {
    pvd_file_.sync();  // the index the checkpoint stands for is on disk
    std::vector<double> times;
    std::string files;
    for (const auto& f : frames_) {
      times.push_back(f.time);
      for (const std::string& file : f.files) files += file + "\n";
    }
    out.put("times", times);
    out.put("parts", static_cast<std::int64_t>(kParts));
    out.put_text("files", files);
  }
  void restore(const fracdem::CheckpointReader& in) override {
    std::vector<double> times;
    in.get("times", times);
    const std::string files = in.text("files");
    const std::int64_t parts = in.has("parts") ? in.scalar<std::int64_t>("parts") : 3;  // 3 before breaks and walls
    if (parts < 1 || parts > kParts)
      throw fracdem::CheckpointError(in.file() + ": vtk: a frame of " + std::to_string(parts) + " parts");
    frames_.clear();
    std::size_t at = 0;
    auto next = [&] {
      const std::size_t e = files.find('\n', at);
      if (e == std::string::npos) throw fracdem::CheckpointError(in.file() + ": vtk: the frame list is cut short");
      std::string f = files.substr(at, e - at);
      at = e + 1;
      return f;
    };
    for (double t : times) {
      Frame f;
      f.time = t;
      for (std::int64_t k = 0; k < parts; ++k) {
        f.files[k] = next();
        if (!f.files[k].empty() && !std::regex_match(f.files[k], frame_pattern()))
          throw fracdem::CheckpointError(in.file() + ": vtk: '" + f.files[k] + "' is not a frame name this output writes");
      }
      frames_.push_back(std::move(f));
    }
    resume_ = true;
  }

  void write(const fracdem::OutputContext& ctx) override {
    const auto& w = ctx.world;
    const auto& P = w.particles;
    const frames::FrameClock clock = frame_clock(ctx);
    const std::string& dir = ctx.out_dir;
    auto points = frames::particle_points(P);
    std::size_t bond_count = 0;
    for (const auto& t : w.bonds) bond_count += t.size();

    Frame f;
    f.time = clock.time_value;
    f.files[kParticles] = write_part(kParticles, frames::particles(w, points), clock, dir);
    if (bonds_) f.files[kBonds] = write_part(kBonds, frames::bonds(w, points, ctx.bond_law_names, broken_bonds_), clock, dir);
    if (polygons_ && P.has_polygons && !P.vertex_x.empty())
      f.files[kPolygons] = write_part(kPolygons, frames::polygons(P), clock, dir);
    // Written from the first frame on, empty until something breaks, so
    // every frame has the same parts (ParaView's filters follow a part by its index).
    if (breaks_ && bond_count > 0) f.files[kBreaks] = write_part(kBreaks, frames::breaks(w, ctx.bond_law_names), clock, dir);
    if (walls_ && !ctx.walls.empty())
      f.files[kWalls] = write_part(kWalls, frames::walls(ctx.walls, ctx.wall_time(), frames::view_box(P)), clock, dir);
    pvd_file_.insert_before_tail(kPvdTail, index_lines(f));  // listed only once scene.pvd lists it
    frames_.push_back(std::move(f));
  }

  void close(const fracdem::OutputContext&) noexcept override {
    pvd_file_.sync();
    pvd_file_.close();
  }

 private:
  struct Frame {
    double time = 0;
    std::string files[kParts];
  };

  frames::FrameClock frame_clock(const fracdem::OutputContext& ctx) const {
    const auto& w = ctx.world;
    frames::FrameClock c;
    c.time = w.time;
    c.step = w.step;
    c.load_step = ctx.observables.find("load_step");
    c.strain = ctx.observables.find("strain");
    std::string axis = time_axis_;
    if (axis == "auto") axis = c.load_step ? "strain" : "time";
    if (axis != "time" && !c.load_step)
      throw fracdem::OutputError(where_ + ".time_axis: '" + axis +
                                 "' is a time axis of quasi-static runs (a quasi_static block); in a dynamic run the "
                                 "strain need not grow from frame to frame: use time or auto");
    if (axis == "time") c.time_value = w.time;
    else if (axis == "load_step") c.time_value = *c.load_step;
    else c.time_value = c.strain ? std::fabs(*c.strain) : 0.0;
    return c;
  }

  // VTK encodes the frame into memory and the kernel's file layer writes the
  // file (fracdem/output_file.hpp): on a full disk or an unwritable name VTK's
  // own file writer aborts the process, the file layer throws a clear error
  // and leaves no partial frame. Not synced: a frame lost in a power cut is
  // written again from the last checkpoint.
  std::string write_part(Part part, vtkPolyData* pd, const frames::FrameClock& clock, const std::string& dir) const {
    frames::add_clock(pd, clock);
    const std::string name = frame_name(kPartNames[part], clock.step);
    const std::string path = dir + "/" + name;
    vtkNew<vtkXMLPolyDataWriter> wr;
    wr->WriteToOutputStringOn();
    wr->SetInputData(pd);
    wr->SetDataModeToBinary();
    if (compression_ == "lz4") wr->SetCompressorTypeToLZ4();
    else if (compression_ == "zlib") wr->SetCompressorTypeToZLib();
    else wr->SetCompressorTypeToNone();
    if (wr->Write() != 1) throw fracdem::OutputError("VTK could not encode the frame " + path);
    fracdem::write_file_atomic(path, wr->GetOutputString(), false);
    return name;
  }

  // The frame's DataSet lines: parts numbered without gaps in the order of kPartNames.
  static std::string index_lines(const Frame& f) {
    std::string s;
    char buf[512];
    int part = 0;
    for (int k = 0; k < kParts; ++k) {
      if (f.files[k].empty()) continue;
      std::snprintf(buf, sizeof buf, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"%d\" name=\"%s\" file=\"%s\"/>\n",
                    f.time, part++, kPartNames[k], f.files[k].c_str());
      s += buf;
    }
    return s;
  }

  void remove_unlisted_frames(const std::string& dir) const {
    std::set<std::string> listed;
    for (const auto& f : frames_)
      for (const std::string& file : f.files) listed.insert(file);
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (std::regex_match(name, frame_pattern()) && !listed.count(name)) std::filesystem::remove(it->path(), ec);
    }
  }

  std::int64_t every_;
  bool resume_ = false;
  bool bonds_, broken_bonds_, polygons_, breaks_, walls_;
  std::string compression_, time_axis_, where_;
  std::string pvd_;
  fracdem::AppendFile pvd_file_;
  std::vector<Frame> frames_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::output, "vtk", "2.0.0", VtkOutput,
               "VTK XML frames (particles, bonds, polygons, breaks, walls) and a scene.pvd time series for ParaView")
