// A Python callable as an analysis of a session (Session::add_analysis): on
// every observation it gets the session and returns one number per column.
// Slow next to a C++ analysis plugin (the GIL, a call per observation), but an
// analysis in a few lines of numpy; the C++ plugins stay the fast path.

#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

#include "bindings.hpp"
#include "fracdem/session.hpp"

namespace fracdem::python {

namespace {

class PythonAnalysis final : public Analysis {
 public:
  PythonAnalysis(std::string name, std::vector<std::string> columns, py::function fn, const Session* session)
      : name_(std::move(name)), columns_(std::move(columns)), fn_(std::move(fn)), session_(session) {}

  ~PythonAnalysis() override {
    py::gil_scoped_acquire gil;
    fn_ = py::function();
  }

  std::vector<std::string> columns() const override { return columns_; }

  void evaluate(const World&, const Observables&, double* out) override {
    py::gil_scoped_acquire gil;
    try {
      // The session's own Python object (pybind11 finds it by its address): the
      // session owns this analysis, so holding a reference would keep both alive.
      py::object r = fn_(py::cast(session_, py::return_value_policy::reference));
      const auto values = values_of(r);
      for (std::size_t k = 0; k < columns_.size(); ++k) out[k] = values[k];
    } catch (py::error_already_set& e) {
      const std::string what = e.what();
      set_pending(std::move(e));
      throw std::runtime_error("analysis '" + name_ + "' (Python) raised: " + what);
    }
  }

 private:
  // A number (one column), a sequence of numbers, or a dict {column: number}.
  std::vector<double> values_of(const py::object& r) const {
    std::vector<double> v;
    if (py::isinstance<py::dict>(r)) {
      const py::dict d = r.cast<py::dict>();
      for (const auto& c : columns_) {
        if (!d.contains(c)) throw std::runtime_error("analysis '" + name_ + "' (Python) returned no value for '" + c + "'");
        v.push_back(d[py::str(c)].cast<double>());
      }
    } else if (py::isinstance<py::sequence>(r) || py::hasattr(r, "__len__")) {
      for (auto x : r) v.push_back(x.cast<double>());
    } else {
      v.push_back(r.cast<double>());
    }
    if (v.size() != columns_.size())
      throw std::runtime_error("analysis '" + name_ + "' (Python) returned " + std::to_string(v.size()) +
                               " values for its " + std::to_string(columns_.size()) + " columns");
    return v;
  }

  std::string name_;
  std::vector<std::string> columns_;
  py::function fn_;
  const Session* session_;
};

}  // namespace

void bind_analysis(py::class_<Session>& session) {
  session.def(
      "_add_analysis",
      [](py::object self, const std::string& name, const std::vector<std::string>& columns, py::function fn) {
        if (columns.empty()) throw py::value_error("add_analysis: give at least one column name");
        Session& s = self.cast<Session&>();
        s.add_analysis(std::make_unique<PythonAnalysis>(name, columns, std::move(fn), &s));
      },
      py::arg("name"), py::arg("columns"), py::arg("fn"));
}

}  // namespace fracdem::python
