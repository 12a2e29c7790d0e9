// fracdem._fracdem: the compiled part of the Python module fracdem, on the
// public Session API. docs/python.md is the user's guide.

#include "bindings.hpp"
#include "fracdem/version.hpp"

PYBIND11_MODULE(_fracdem, m) {
  namespace py = fracdem::python::py;
  m.doc() = "fracdem's kernel: scenes, sessions, checkpoints (the public API of fracdem/session.hpp)";
  m.attr("__version__") = fracdem::kVersion;
  m.attr("abi_version") = fracdem::kAbiVersion;
  fracdem::python::bind_errors(m);
  fracdem::python::bind_scene(m);
  fracdem::python::bind_session(m);
}
