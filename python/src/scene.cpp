// Scenes from Python: from a file, from YAML text, or from a tree of dicts and
// lists with the schema of a scene file. All three go through the kernel's one
// loader, so defaults, --set overrides and every error message are the same;
// a tree's errors are located by key path ("bonds[0].E").

#include <cmath>
#include <optional>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "fracdem/errors.hpp"
#include "fracdem/session.hpp"

namespace fracdem::python {

SceneValue to_scene_value(const py::handle& v, const std::string& path) {
  if (v.is_none()) return SceneValue();
  // bool before int: a Python bool is an int.
  if (py::isinstance<py::bool_>(v)) return SceneValue(v.cast<bool>());
  if (py::isinstance<py::int_>(v)) {
    try {
      return SceneValue(v.cast<long long>());
    } catch (const py::cast_error&) {
      throw SceneError(path, {SceneIssue{"", 0, 0, path, "expected an integer of at most 64 bits, found " +
                                                             py::str(v).cast<std::string>()}});
    }
  }
  if (py::isinstance<py::float_>(v)) return SceneValue(v.cast<double>());
  if (py::isinstance<py::str>(v)) return SceneValue(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    SceneValue::Map m;
    for (auto item : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first))
        throw SceneError(path, {SceneIssue{"", 0, 0, path, "expected string keys, found the key " +
                                                               py::repr(item.first).cast<std::string>()}});
      const std::string key = item.first.cast<std::string>();
      m.emplace_back(key, to_scene_value(item.second, path.empty() ? key : path + "." + key));
    }
    return SceneValue(std::move(m));
  }
  // Lists, tuples and one-dimensional numpy arrays: any sequence that is not a string.
  if (py::isinstance<py::sequence>(v) && !py::isinstance<py::bytes>(v)) {
    SceneValue::List l;
    std::size_t k = 0;
    for (auto item : v.cast<py::sequence>()) l.push_back(to_scene_value(item, path + "[" + std::to_string(k++) + "]"));
    return SceneValue(std::move(l));
  }
  // numpy scalars and anything else that converts to a float (np.float64 is a float already).
  if (py::hasattr(v, "__index__")) return SceneValue(v.attr("__index__")().cast<long long>());
  if (py::hasattr(v, "__float__")) return SceneValue(v.attr("__float__")().cast<double>());
  throw SceneError(path, {SceneIssue{"", 0, 0, path,
                                     "expected a dict, list, string, number, boolean or None, found a " +
                                         py::str(py::type::of(v).attr("__name__")).cast<std::string>()}});
}

namespace {

LoadOptions options(const std::vector<std::string>& set, std::optional<std::uint64_t> seed) {
  LoadOptions o;
  o.set = set;
  o.seed = seed;
  return o;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<CheckedScene>(m, "Scene",
                           "A scene read and checked against the schema of every plugin it names, every default "
                           "filled in. Build one with fracdem.load(), fracdem.scene() or fracdem.scene_from_text().")
      .def_property_readonly("file", &CheckedScene::file, "the scene file, or the name given to a scene built in code")
      .def_property_readonly("seed", &CheckedScene::seed, "the seed of the scene's random streams")
      .def_property_readonly("quasi_static", &CheckedScene::quasi_static, "whether the scene has a quasi_static block")
      .def("resolved_yaml", py::overload_cast<>(&CheckedScene::resolved_yaml, py::const_),
           "the scene with every default filled in, as scene.resolved.yaml holds it")
      .def("__repr__", [](const CheckedScene& s) {
        return "<fracdem.Scene " + s.file() + " seed " + std::to_string(s.seed()) + ">";
      });

  m.def(
      "_load_file",
      [](const std::string& path, const std::vector<std::string>& set, std::optional<std::uint64_t> seed) {
        py::gil_scoped_release nogil;
        return CheckedScene::from_file(path, options(set, seed));
      },
      py::arg("path"), py::arg("set"), py::arg("seed"));
  m.def(
      "_load_text",
      [](const std::string& text, const std::string& name, const std::vector<std::string>& set,
         std::optional<std::uint64_t> seed) {
        py::gil_scoped_release nogil;
        return CheckedScene::from_text(text, name, options(set, seed));
      },
      py::arg("text"), py::arg("name"), py::arg("set"), py::arg("seed"));
  m.def(
      "_load_tree",
      [](const py::dict& tree, const std::string& name, const std::vector<std::string>& set,
         std::optional<std::uint64_t> seed) {
        const SceneValue v = to_scene_value(tree, "");
        py::gil_scoped_release nogil;
        return CheckedScene::from_value(v, name, options(set, seed));
      },
      py::arg("tree"), py::arg("name"), py::arg("set"), py::arg("seed"));
  m.def(
      "_checkpoint_scene",
      [](const std::string& path) {
        CheckpointFile f;
        {
          py::gil_scoped_release nogil;
          f = read_checkpoint(path);
        }
        return py::make_tuple(f.scene_text, f.scene_file);
      },
      py::arg("path"), "the resolved scene a checkpoint holds, and the file it came from");
}

}  // namespace fracdem::python
