#include "measurement.hpp"

#include <numeric>

#include "build_error.hpp"
#include "fracdem/parallel.hpp"

namespace fracdem {

namespace {

// Path-halving union–find over a caller-owned parent array (no allocation per check).
std::uint32_t uf_find(std::vector<std::uint32_t>& parent, std::uint32_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

Measurement::Measurement(const Scene& scene, const World& world, const PluginSet& plugins, const LoadClock& clock)
    : world_(world), plugins_(plugins), clock_(clock) {
  const auto& loadings = plugins_.loadings;
  for (const auto* a : plugins_.analyses) analysis_columns_.push_back(a->columns());
  for (std::size_t k = 0; k < loadings.size(); ++k)
    if (loadings[k]->imposes_strain()) {
      if (strain_loading_ >= 0)
        fail(scene.loading()[k], "", "a second loading that imposes the strain; " +
                                         scene.loading()[strain_loading_].path +
                                         " already does (the strain observable needs one)");
      strain_loading_ = static_cast<int>(k);
    }
  // Strain and stress come from the outermost loading groups along the axis.
  const auto& P = world_.particles;
  axis_ = scene.measure.has("axis") && scene.measure.string("axis") == "y" ? 1 : 0;
  double cmin = 1e300, cmax = -1e300;
  for (std::size_t k = 0; k < loadings.size(); ++k) {
    const auto& m = loadings[k]->members();
    if (m.empty()) continue;
    double c = 0;
    for (auto p : m) c += axis_ ? P.y0[p] : P.x0[p];
    c /= m.size();
    if (c < cmin) cmin = c, lo_ = static_cast<int>(k);
    if (c > cmax) cmax = c, hi_ = static_cast<int>(k);
  }
  if (lo_ == hi_) lo_ = hi_ = -1;
  gauge_length_ = lo_ >= 0 ? cmax - cmin : 0.0;
}

void Measurement::add(std::string name, std::function<double()> value) {
  columns_.emplace_back(std::move(name), std::move(value));
}

std::vector<std::string> Measurement::names() const {
  std::vector<std::string> n;
  for (const auto& c : columns_) n.push_back(c.first);
  for (const auto& cols : analysis_columns_) n.insert(n.end(), cols.begin(), cols.end());
  return n;
}

Observables Measurement::observe() const {
  Observables o;
  o.names.reserve(columns_.size());
  o.values.reserve(columns_.size());
  for (const auto& [name, value] : columns_) {
    o.names.push_back(name);
    o.values.push_back(value());
  }
  // Analyses see the kernel's columns and append their own.
  for (std::size_t k = 0; k < plugins_.analyses.size(); ++k) {
    const auto& cols = analysis_columns_[k];
    analysis_values_.assign(cols.size(), 0.0);
    plugins_.analyses[k]->evaluate(world_, o, analysis_values_.data());
    o.names.insert(o.names.end(), cols.begin(), cols.end());
    o.values.insert(o.values.end(), analysis_values_.begin(), analysis_values_.end());
  }
  return o;
}

double Measurement::strain() const {
  const auto& P = world_.particles;
  if (strain_loading_ >= 0) return plugins_.loadings[strain_loading_]->imposed_strain(clock_.now());
  if (lo_ < 0) return 0.0;
  auto mean_u = [&](const Loading& l) {
    double u = 0;
    for (auto p : l.members()) u += axis_ ? P.y[p] - P.y0[p] : P.x[p] - P.x0[p];
    return u / l.members().size();
  };
  return (mean_u(*plugins_.loadings[hi_]) - mean_u(*plugins_.loadings[lo_])) / gauge_length_;
}

double Measurement::load() const {
  const auto& P = world_.particles;
  if (strain_loading_ >= 0) {
    const Loading& l = *plugins_.loadings[strain_loading_];
    return l.imposed_stress(world_) * (l.strain_axis() ? world_.section_y : world_.section_x);
  }
  double load = 0;
  // The material pulls the upper group back: its reaction is minus the force on it.
  if (lo_ >= 0)
    for (auto p : plugins_.loadings[hi_]->members()) load -= axis_ ? P.fy[p] : P.fx[p];
  return load;
}

double Measurement::stress() const {
  if (strain_loading_ >= 0) return plugins_.loadings[strain_loading_]->imposed_stress(world_);
  if (lo_ < 0) return 0.0;
  return load() / (axis_ ? world_.section_y : world_.section_x);
}

double Measurement::kinetic_energy() const {
  const auto& P = world_.particles;
  const double *m = P.mass.data(), *vx = P.vx.data(), *vy = P.vy.data();
  const double *I = P.has_rotations ? P.inertia.data() : nullptr, *om = P.has_rotations ? P.omega.data() : nullptr;
  // Every observed row and every relaxation check of the quasi-static driver;
  // parallel_sum's fixed blocks keep the bits independent of the thread count.
  return parallel_add(static_cast<long>(P.n), [=](long p, double& e) {
    e += 0.5 * m[p] * (vx[p] * vx[p] + vy[p] * vy[p]);
    if (I) e += 0.5 * I[p] * om[p] * om[p];
  });
}

bool Measurement::broken_in_two() const {
  if (lo_ < 0) return false;
  auto& parent = uf_parent_;
  auto& lo_root = uf_mark_;
  parent.resize(world_.particles.n);  // allocates on the first call only
  lo_root.assign(world_.particles.n, 0);
  std::iota(parent.begin(), parent.end(), 0u);
  for (auto& t : world_.bonds)
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) parent[uf_find(parent, t.i[b])] = uf_find(parent, t.j[b]);
  for (auto p : plugins_.loadings[lo_]->members()) lo_root[uf_find(parent, p)] = 1;
  for (auto p : plugins_.loadings[hi_]->members())
    if (lo_root[uf_find(parent, p)]) return false;
  return true;
}

}  // namespace fracdem
