// fracdem._fracdem._Session: the kernel's Session for Python. The columns of
// particles, bonds, contacts and breaks come out as read-only numpy arrays over
// the kernel's own storage (no copy; the array keeps the session alive). Long
// calls (stepping, the run) release the GIL, so the kernel's OpenMP threads run
// as in `fracdem run`; a Python watcher takes it back only when it is due.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <omp.h>

#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "bindings.hpp"
#include "fracdem/session.hpp"

namespace fracdem::python {

namespace {

// A read-only numpy view of `n` values of type T at `data`, owned by `owner`.
template <class T>
py::array view(const T* data, std::size_t n, const py::handle& owner) {
  static const T none{};
  // numpy allocates when handed no pointer; an empty column still views.
  py::array a(py::dtype::of<T>(), {n}, {sizeof(T)}, n ? data : &none, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
template <class T>
py::array view(const std::vector<T>& v, const py::handle& owner) {
  return view(v.data(), v.size(), owner);
}

// BreakEvent as a numpy record, field by field at the struct's own offsets.
py::dtype break_dtype() {
  py::list names, formats, offsets;
  const auto field = [&](const char* name, const char* format, std::size_t offset) {
    names.append(name), formats.append(format), offsets.append(offset);
  };
  field("step", "<i8", offsetof(BreakEvent, step));
  field("time", "<f8", offsetof(BreakEvent, time));
  field("element", "<u8", offsetof(BreakEvent, element));
  field("table", "<u4", offsetof(BreakEvent, table));
  field("bond", "<u4", offsetof(BreakEvent, bond));
  field("x", "<f8", offsetof(BreakEvent, x));
  field("y", "<f8", offsetof(BreakEvent, y));
  field("cause", "u1", offsetof(BreakEvent, cause));
  field("bond_strain", "<f8", offsetof(BreakEvent, bond_strain));
  field("bond_force", "<f8", offsetof(BreakEvent, bond_force));
  field("strain", "<f8", offsetof(BreakEvent, strain));
  py::dict spec;
  spec["names"] = names, spec["formats"] = formats, spec["offsets"] = offsets;
  spec["itemsize"] = sizeof(BreakEvent);
  return py::dtype::from_args(spec);
}

py::dict bond_table(const BondTable& T, const py::handle& owner) {
  py::dict d;
  d["law"] = T.law;
  d["family"] = T.family;
  d["i"] = view(T.i, owner), d["j"] = view(T.j, owner), d["id"] = view(T.id, owner);
  d["broken"] = view(T.broken, owner);
  const std::pair<const char*, const std::vector<double>*> columns[] = {
      {"rest_length", &T.rest_length}, {"width", &T.width}, {"inclination", &T.inclination},
      {"strain", &T.strain},           {"axial_force", &T.axial_force}, {"fxi", &T.fxi},
      {"fyi", &T.fyi},                 {"phi_i", &T.phi_i}, {"phi_j", &T.phi_j},
      {"ti", &T.ti},                   {"tj", &T.tj},       {"shear_force", &T.shear_force},
      {"energy", &T.energy}};
  // A column a law does not fill (beam columns of a spring) is left out.
  for (const auto& [name, col] : columns)
    if (col->size() == T.size()) d[name] = view(*col, owner);
  return d;
}

py::dict contact_table(const ContactTable& C, const py::handle& owner) {
  py::dict d;
  d["i"] = view(C.i, owner), d["j"] = view(C.j, owner);
  const std::pair<const char*, const std::vector<double>*> columns[] = {
      {"overlap", &C.overlap}, {"normal_force", &C.normal_force}, {"fxi", &C.fxi}, {"fyi", &C.fyi},
      {"ti", &C.ti},           {"tj", &C.tj},                     {"slip", &C.slip}};
  for (const auto& [name, col] : columns)
    if (col->size() == C.size()) d[name] = view(*col, owner);
  return d;
}

// What the run's watcher does between steps: the `until` bound, the Python
// callback every `every` steps (load steps in a quasi-static run), and Ctrl-C.
struct Watcher {
  Watcher(Session& s, py::object self_, py::object cb, std::int64_t n, std::optional<double> u)
      : session(s), self(std::move(self_)), callback(std::move(cb)), every(n), until(u) {}
  Session& session;
  py::object self;
  py::object callback;  // None: none
  std::int64_t every = 0;
  std::optional<double> until;
  std::atomic<bool> interrupt{false};
  std::optional<py::error_already_set> error;  // what the callback or a signal raised
  std::int64_t calls = 0;

  bool operator()() {
    ++calls;
    if (until && (session.quasi_static() ? session.applied_strain() : session.time()) >= *until * (1 - 1e-12))
      return false;
    const std::int64_t count = session.quasi_static() ? session.load_step() : session.step_count();
    const bool due = !callback.is_none() && every > 0 && count % every == 0;
    // Signals are looked at every 64 steps of a dynamic run (the GIL costs about
    // a microsecond) and after every load step of a quasi-static one (the
    // watcher is called only then, and a load step can take thousands of steps).
    if (!due && !session.quasi_static() && calls % 64 != 0) return true;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      // Ctrl-C: stop as on SIGINT in `fracdem run` (checkpoint, then close),
      // and raise the KeyboardInterrupt once the run has ended.
      error.emplace();
      interrupt = true;
      return true;
    }
    if (!due) return true;
    try {
      py::object r = callback(self);
      return r.is_none() || r.cast<bool>();
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt)) {  // Ctrl-C while the callback ran
        error.emplace(std::move(e));
        interrupt = true;
        return true;
      }
      const std::string what = e.what();
      error.emplace(std::move(e));
      // The run fails like on any error: the state written, outputs closed, run.json "failed".
      throw std::runtime_error("the Python callback raised: " + what);
    }
  }
};

}  // namespace

// A checkpoint kept in memory (Session.changed()): the sections, opaque to Python.
struct CheckpointData {
  std::vector<CheckpointSection> sections;
};

void bind_session(py::module_& m) {
  py::class_<CheckpointData>(m, "_CheckpointData");
  py::class_<Session> session(m, "_Session");
  bind_analysis(session);
  session
      .def(py::init([](const CheckedScene& scene) {
             py::gil_scoped_release nogil;
             return std::make_unique<Session>(scene);
           }),
           py::arg("scene"))
      .def_property_readonly("scene", &Session::scene, "the fracdem.Scene this session was built from")
      .def("prepare", &Session::prepare, py::call_guard<py::gil_scoped_release>(),
           "Boundary conditions at t = 0, the first neighbour build, the time-step check and the initial forces. "
           "Once; run() prepares by itself, a restored session is prepared.")
      .def_property_readonly("prepared", &Session::prepared, "whether prepare() has run")
      .def(
          "_step",
          [](Session& s, std::int64_t n, int threads) {
            py::gil_scoped_release nogil;
            omp_set_num_threads(std::max(1, threads));
            s.step(n);
          },
          py::arg("n"), py::arg("threads"))
      .def(
          "_run",
          [](Session& s, const std::string& out, int threads, bool quiet, const py::object& callback,
             std::int64_t every, std::optional<double> until) {
            Watcher w(s, py::cast(&s, py::return_value_policy::reference), callback, every, until);
            RunSettings settings;
            settings.out_dir = out;
            settings.threads = threads;
            settings.quiet = quiet;
            settings.interrupt = &w.interrupt;
            // Every step: the watcher itself is a counter and a comparison, and
            // takes the GIL only when its callback is due or every 64th call (Ctrl-C).
            settings.watch = std::ref(w);
            settings.watch_every = 1;
            RunResult r;
            {
              py::gil_scoped_release nogil;
              r = s.run(settings);
            }
            if (w.error) throw std::move(*w.error);
            raise_pending();  // an analysis's own exception
            py::dict d;
            d["status"] = r.status == RunStatus::Completed ? "completed"
                          : r.status == RunStatus::Interrupted ? "interrupted" : "failed";
            d["stop_reason"] = r.stop_reason;
            d["steps"] = r.steps;
            d["wall_seconds"] = r.wall_seconds;
            return d;
          },
          py::arg("out"), py::arg("threads"), py::arg("quiet"), py::arg("callback"), py::arg("every"),
          py::arg("until"))
      // Changing the state between steps.
      .def(
          "_set_velocities",
          [](Session& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& vx,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& vy) {
            if (vx.ndim() != 1 || vy.ndim() != 1)
              throw py::value_error("set_velocities: expected one-dimensional arrays of the particles' velocities");
            s.set_velocities({vx.data(), static_cast<std::size_t>(vx.size())},
                             {vy.data(), static_cast<std::size_t>(vy.size())});
          },
          py::arg("vx"), py::arg("vy"))
      .def("move_group", &Session::move_group, py::arg("group"), py::arg("dx"), py::arg("dy"),
           "moves the generator's named group rigidly by (dx, dy) between steps (positions, not the reference "
           "positions: a displacement); the forces are evaluated anew and the integrator starts over; returns "
           "how many particles moved")
      .def("_checkpoint_data", [](const Session& s) { return CheckpointData{s.checkpoint()}; })
      .def(
          "_restore_data",
          [](Session& s, const CheckpointData& d, const std::string& name, bool allow_changes) {
            CheckpointFile f;
            f.path = name;
            f.sections = d.sections;
            py::gil_scoped_release nogil;
            s.restore(f, allow_changes);
          },
          py::arg("data"), py::arg("name"), py::arg("allow_changes"))
      // Looking.
      .def_property_readonly("step_count", &Session::step_count, "steps taken since t = 0")
      .def_property_readonly("time", &Session::time, "the simulated time (s)")
      .def_property_readonly("quasi_static", &Session::quasi_static, "whether the scene has a quasi_static block")
      .def_property_readonly("applied_strain", &Session::applied_strain,
                             "the strain the loadings impose now (the observable strain)")
      .def_property_readonly("load_step", &Session::load_step, "the quasi-static driver's load step; 0 in a dynamic run")
      .def("particle_column_names", &Session::particle_column_names,
           "the names of the particle columns (the rotational ones only in scenes with rotations)")
      .def(
          "_particle",
          [](py::object self, const std::string& name) {
            const auto col = self.cast<Session&>().particle_column(name);
            return view(col.data(), col.size(), self);
          },
          py::arg("name"))
      .def(
          "group", [](py::object self) { return view(self.cast<Session&>().particles().group, self); },
          "the group bit flags per particle (bit k: membership of group_names[k]), a read-only view")
      .def_property_readonly(
          "group_names", [](const Session& s) { return s.world().group_names; },
          "the generator's named particle groups, by bit")
      .def("_bond_tables",
           [](py::object self) {
             py::list out;
             for (const BondTable& T : self.cast<Session&>().bond_tables()) out.append(bond_table(T, self));
             return out;
           })
      .def("_contacts", [](py::object self) { return contact_table(self.cast<Session&>().contacts(), self); })
      .def("_breaks",
           [](py::object self) {
             const auto b = self.cast<Session&>().breaks();
             // Made once and never freed: a static py::object would be released
             // after the interpreter has finalised, without the GIL.
             static const py::dtype& dt = *new py::dtype(break_dtype());
             const BreakEvent none{};
             py::array a(dt, {b.size()}, {sizeof(BreakEvent)}, b.empty() ? &none : b.data(), self);
             py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
             return a;
           })
      .def_property_readonly("break_cause_names",  // doc below
                             [](const Session& s) {
                               std::vector<std::string> names;
                               for (const auto& c : s.world().break_causes.table()) names.push_back(c.name);
                               return names;
                             },
                             "the name of each break cause code (breaks['cause'] indexes it; '' for unused codes)")
      .def("observables",
           [](const Session& s) {
             const Observables o = s.observables();
             py::dict d;
             for (std::size_t k = 0; k < o.names.size(); ++k) d[py::str(o.names[k])] = o.values[k];
             return d;
           },
           "every observable of the current state, {name: value} (computed on request, the analyses included)")
      .def("observable", &Session::observable, py::arg("name"),
           "one observable of the current state by name; an unknown name is a SessionError listing them")
      .def("observable_names", &Session::observable_names, "the names observables() has, in the CSV's order")
      // Checkpoints.
      .def("write_checkpoint", &Session::write_checkpoint, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
           "writes the whole state to the checkpoint file `path` (atomically); Session.from_checkpoint continues it")
      .def(
          "restore",
          [](Session& s, const std::string& path, bool allow_changes) {
            py::gil_scoped_release nogil;
            s.restore(read_checkpoint(path), allow_changes);
          },
          py::arg("path"), py::arg("allow_changes") = false,
          "puts the checkpoint `path` into this freshly built session of the same scene (a checkpoint of another "
          "scene is a CheckpointError listing what differs, unless allow_changes)")
      .def_property_readonly("restarted", &Session::restarted, "whether the state came from a checkpoint")
      // Outputs of a session stepped by hand.
      .def("open_outputs", &Session::open_outputs, py::arg("out"), py::call_guard<py::gil_scoped_release>(),
           "opens the scene's outputs in the folder `out` for a session stepped by hand (after prepare())")
      .def("write_outputs", &Session::write_outputs, py::arg("force") = true, py::call_guard<py::gil_scoped_release>(),
           "writes the current state to every output (force) or to those due at this step")
      .def("close_outputs", &Session::close_outputs, py::call_guard<py::gil_scoped_release>(),
           "closes the outputs, leaving complete files and run.json 'completed'")
      .def("describe_pipeline", &Session::describe_pipeline, "what `fracdem run --dry-run` prints for this scene")
      .def_property_readonly("warnings", &Session::warnings,
                             "warnings for the user from prepare() and restore() (a time step near the limit, ...)");
}

}  // namespace fracdem::python
