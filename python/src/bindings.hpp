#pragma once
// The pieces of the Python module fracdem._fracdem (python/src/): each file
// binds one part of the public Session API (fracdem/session.hpp) and nothing
// private. The Python package fracdem (python/fracdem/) wraps these.

#include <pybind11/pybind11.h>

#include "fracdem/scene_value.hpp"
#include "fracdem/session.hpp"

namespace fracdem::python {

namespace py = pybind11;

// The kernel's exceptions as Python classes (errors.cpp): SceneError with its
// issues, BuildError, InstabilityError, SessionError, CheckpointError.
void bind_errors(py::module_& m);
// CheckedScene, loading from a file, text or a tree of dicts and lists (scene.cpp).
void bind_scene(py::module_& m);
// Session: stepping, the run with a watcher, views of the columns, checkpoints (session.cpp).
void bind_session(py::module_& m);

// A Python callable as an analysis of a session (analysis.cpp).
void bind_analysis(py::class_<Session>& session);

// An exception a Python callable raised inside the kernel (an analysis): kept
// here while the kernel unwinds with a C++ exception, raised again in its place
// when that reaches Python (errors.cpp).
void set_pending(py::error_already_set e);
// Throws the pending Python error, if any (after a run that failed from it).
bool raise_pending();

// A Python value of dicts, lists, strings, numbers, booleans and None as the
// tree a scene file holds; a key path names anything else (scene.cpp).
SceneValue to_scene_value(const py::handle& value, const std::string& path);

}  // namespace fracdem::python
