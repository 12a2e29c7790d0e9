// The progress line of a run as its scene sets it up: the observables of
// measure.progress (checked against the run's columns before any step) and
// the limits its ETA is taken from (stop_conditions.hpp).

#include <algorithm>
#include <cstdio>

#include "build_error.hpp"
#include "diagnostics.hpp"
#include "run_report.hpp"
#include "simulation.hpp"

namespace fracdem {

std::vector<std::string> split_progress_names(const std::string& text) {
  std::vector<std::string> names;
  std::string cur;
  for (char ch : text + ",") {
    if (ch == ',' || ch == ' ' || ch == '\t') {
      if (!cur.empty()) names.push_back(cur), cur.clear();
    } else {
      cur += ch;
    }
  }
  return names;
}

void Simulation::check_progress_names() {
  if (!scene_.measure.has("progress")) return;
  const std::vector<std::string> known = measure_.names();
  progress_names_ = split_progress_names(scene_.measure.string("progress"));
  for (const auto& name : progress_names_) {
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    const std::string near = nearest_name(name, known);
    throw BuildError(Diagnostic{Location{scene_.file}, "measure.progress",
                                "no observable '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                    " to show on the progress line; the observables of this scene are: " + join(known)}
                         .format());
  }
}

void Simulation::setup_progress(ProgressLine& p) const {
  if (qs_) p.set_quasi_static(&qs_->state.load_step);
  p.set_limits([this] { return stops_.progress(qs_ ? qs_->state.load_step : -1, &recorder_.last()); });
  if (progress_names_.empty()) return;
  // The last observation's values: every load step in a quasi-static run, the
  // rows of the outputs (and the first state) in a dynamic one.
  p.set_shown([this] {
    std::string s;
    const Observables& o = recorder_.last();
    for (const auto& name : progress_names_) {
      const double* v = o.find(name);
      char b[32] = "-";  // not observed yet
      if (v) std::snprintf(b, sizeof b, "%.4g", *v);
      s += (s.empty() ? "" : "  ") + name + " " + b;
    }
    return s;
  });
}

}  // namespace fracdem
