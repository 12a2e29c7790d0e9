// fracdem._fracdem: the compiled part of the Python module fracdem, on the
// public Session API. docs/python.md is the user's guide.

#include <dlfcn.h>

#include "bindings.hpp"
#include "fracdem/session.hpp"
#include "fracdem/version.hpp"

PYBIND11_MODULE(_fracdem, m) {
  namespace py = fracdem::python::py;
  m.doc() = "fracdem's kernel: scenes, sessions, checkpoints (the public API of fracdem/session.hpp)";
  m.attr("__version__") = fracdem::kVersion;
  m.attr("abi_version") = fracdem::kAbiVersion;
  fracdem::python::bind_errors(m);
  fracdem::python::bind_scene(m);
  fracdem::python::bind_session(m);
  m.def(
      "_kernel_library",
      [] {
        // The kernel library this module is linked with: the runner and the
        // plugins lie beside it (bin/ and lib/fracdem/plugins/).
        Dl_info info{};
        if (!dladdr(reinterpret_cast<void*>(&fracdem::read_checkpoint), &info) || !info.dli_fname)
          throw std::runtime_error("cannot find the fracdem kernel library (dladdr)");
        return std::string(info.dli_fname);
      },
      "the path of the kernel library (libfracdem.so) this module uses");
}
