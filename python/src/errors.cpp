// The kernel's exceptions as Python classes, with the kernel's messages as
// they stand (they name the file or key path, what was expected and found).
//
//   fracdem.Error                 every error of the kernel
//   ├── SceneError                a scene that does not validate; .issues lists them all
//   ├── BuildError                a valid scene that cannot be built
//   ├── InstabilityError          a run that blew up (names the step and particle)
//   ├── SessionError              the API used out of order
//   └── CheckpointError           a checkpoint that cannot be read or restored

#include <exception>
#include <optional>

#include "bindings.hpp"
#include "fracdem/checkpoint.hpp"
#include "fracdem/errors.hpp"

namespace fracdem::python {

namespace {

// The Python classes, created once at import; static because the translator is
// a plain function. They live as long as the module (the interpreter).
struct ErrorTypes {
  PyObject* base = nullptr;
  PyObject* scene = nullptr;
  PyObject* build = nullptr;
  PyObject* instability = nullptr;
  PyObject* session = nullptr;
  PyObject* checkpoint = nullptr;
};
ErrorTypes types;

// At most one at a time: Python drives one session call at a time.
std::optional<py::error_already_set> pending;

PyObject* make_type(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("fracdem.") + name;
  PyObject* t = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!t) throw py::error_already_set();
  m.attr(name) = py::handle(t);
  return t;
}

// A SceneError instance: the message (one line per issue) and .issues, a list
// of dicts {file, line, column, key, message}, .file the scene's name.
void raise_scene_error(const SceneError& e) {
  py::list issues;
  for (const SceneIssue& i : e.issues()) {
    py::dict d;
    d["file"] = i.file;
    d["line"] = i.line;
    d["column"] = i.column;
    d["key"] = i.key;
    d["message"] = i.message;
    d["text"] = i.text();
    issues.append(d);
  }
  py::object err = py::reinterpret_borrow<py::object>(types.scene)(py::str(e.what()));
  err.attr("issues") = issues;
  err.attr("file") = e.file();
  PyErr_SetObject(types.scene, err.ptr());
}

void translate(std::exception_ptr p) {
  if (pending) {  // the kernel unwound from a Python error: raise that one
    py::error_already_set e = std::move(*pending);
    pending.reset();
    e.restore();
    return;
  }
  try {
    if (p) std::rethrow_exception(p);
  } catch (const SceneError& e) {
    raise_scene_error(e);
  } catch (const BuildError& e) {
    PyErr_SetString(types.build, e.what());
  } catch (const InstabilityError& e) {
    PyErr_SetString(types.instability, e.what());
  } catch (const SessionError& e) {
    PyErr_SetString(types.session, e.what());
  } catch (const CheckpointError& e) {
    PyErr_SetString(types.checkpoint, e.what());
  } catch (const std::runtime_error& e) {  // a plugin's own error: fracdem.Error (a RuntimeError)
    PyErr_SetString(types.base, e.what());
  }
}

}  // namespace

void set_pending(py::error_already_set e) { pending.emplace(std::move(e)); }

bool raise_pending() {
  if (!pending) return false;
  py::error_already_set e = std::move(*pending);
  pending.reset();
  throw e;
}

void bind_errors(py::module_& m) {
  types.base = make_type(m, "Error", PyExc_RuntimeError, "An error of the fracdem kernel.");
  types.scene = make_type(m, "SceneError", types.base,
                          "A scene that does not validate. str() lists every error, one per line; .issues has them "
                          "as dicts (file, line, column, key, message, text), .file the scene's name.");
  types.build = make_type(m, "BuildError", types.base, "A valid scene that cannot be built.");
  types.instability = make_type(m, "InstabilityError", types.base,
                                "A run that cannot go on (non-finite state, energy blow-up); names step and particle.");
  types.session = make_type(m, "SessionError", types.base, "The session API used out of order.");
  types.checkpoint = make_type(m, "CheckpointError", types.base, "A checkpoint that cannot be read or restored.");
  py::register_exception_translator(&translate);
}

}  // namespace fracdem::python
