// Observables of the HPFRCC specimens (Wittel et al. Figs. 19–22, docs/models/hpfrcc.md):
// how the matrix cracks and what the fibres do.
//  - matrix_broken: broken bonds of the `matrix` family;
//  - fibers_intact, fibers_pulled_out, fibers_ruptured: the fibre population
//    (break causes of fiber_pullout, docs/physics.md "Fibre pull-out");
//  - fiber_stress: the fibres' share of the stress along `axis`, the virial
//    (Love–Weber) stress of the fibre bonds, (1/A) Σ F_b d_a²/l over the intact
//    fibres (F_b the in-plane tension, d the chord, l its length, A = section_x ×
//    section_y); compare it with `stress` for the load the fibres bridge;
//  - cracks: clusters of broken matrix bonds with at least min_crack_bonds bonds,
//    two broken bonds being of one crack when their midpoints at the break lie
//    within join_distance (default 1.5 L_c from the scene's spacing: a straight
//    crack across a square lattice cuts parallel bonds one spacing apart that
//    share no particle, so joining by shared ends would split every crack);
//  - crack_zone_width: the 5–95 % range of the broken matrix bonds' positions
//    along `axis` (Wittel et al.'s "the larger v_f gets, the wider the crack zone").
// Evaluated on observation steps only; the buffers are reused.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"

namespace {

using fracdem::BreakCause;

class HpfrccAnalysis final : public fracdem::Analysis {
 public:
  explicit HpfrccAnalysis(const fracdem::Params& p)
      : axis_(p.string("axis") == "y" ? 1 : 0), join_(p.number("join_distance")),
        min_bonds_(static_cast<std::size_t>(p.integer("min_crack_bonds"))), where_(p.where()) {}

  static void describe(fracdem::Schema& s) {
    s.string("axis").choices({"x", "y"}).fallback(std::string("x")).doc(
        "axis along which crack_zone_width is measured (the loading axis in tension)");
    s.number("join_distance").unit("m").positive().required().doc(
        "broken matrix bonds whose midpoints lie this close belong to one crack (1.5 L_c is a good choice)");
    s.integer("min_crack_bonds").min(1).fallback(std::int64_t{3}).doc(
        "smallest cluster of broken matrix bonds counted as a crack");
  }

  void init(const fracdem::World& w) override {
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      if (w.bonds[t].family == "matrix") matrix_.push_back(t);
      if (w.bonds[t].family == "fiber") fiber_.push_back(t);
    }
    if (matrix_.empty())
      throw std::runtime_error(where_ + ": the hpfrcc analysis needs the bonds of family 'matrix' (generator hpfrcc)");
  }

  std::vector<std::string> columns() const override {
    return {"matrix_broken", "fibers_intact", "fibers_pulled_out", "fibers_ruptured", "fiber_stress", "cracks",
            "crack_zone_width"};
  }

  void evaluate(const fracdem::World& w, const fracdem::Observables&, double* out) override {
    double intact = 0, virial = 0;
    const auto& P = w.particles;
    for (auto t : fiber_) {
      const auto& tab = w.bonds[t];
      for (std::size_t b = 0; b < tab.size(); ++b) {
        if (tab.broken[b]) continue;
        intact += 1;
        const double dx = P.x[tab.j[b]] - P.x[tab.i[b]], dy = P.y[tab.j[b]] - P.y[tab.i[b]];
        const double d = axis_ ? dy : dx, l = std::hypot(dx, dy);
        if (l > 0) virial += tab.axial_force[b] * d * d / l;
      }
    }
    const double load = virial / (w.section_x * w.section_y);
    double pulled = 0, ruptured = 0;
    xs_.clear(), ys_.clear();
    for (const auto& e : w.breaks) {
      if (e.cause == BreakCause::PullOut) pulled += 1;
      else if (e.cause == BreakCause::FiberRupture) ruptured += 1;
      if (std::find(matrix_.begin(), matrix_.end(), e.table) != matrix_.end()) xs_.push_back(e.x), ys_.push_back(e.y);
    }
    out[0] = static_cast<double>(xs_.size());
    out[1] = intact, out[2] = pulled, out[3] = ruptured, out[4] = load;
    out[5] = static_cast<double>(count_cracks());
    out[6] = zone_width(axis_ ? ys_ : xs_);
  }

 private:
  // Union–find over the broken bonds, candidates from a grid of join_distance cells.
  std::size_t count_cracks() {
    const std::size_t n = xs_.size();
    if (n == 0) return 0;
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
    auto find = [&](std::size_t a) {
      while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
      return a;
    };
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    auto cell = [&](std::size_t k) {
      return std::pair<long, long>{static_cast<long>(std::floor(xs_[k] / join_)), static_cast<long>(std::floor(ys_[k] / join_))};
    };
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return cell(a) < cell(b) || (cell(a) == cell(b) && a < b); });
    // Sorted by cell: the bonds of cell (cx, cy + d) for d in −1..1 and the three
    // columns cx − 1..cx + 1 are found by binary search.
    for (std::size_t k = 0; k < n; ++k) {
      const auto [cx, cy] = cell(k);
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy) {
          const std::pair<long, long> c{cx + dx, cy + dy};
          auto lo = std::lower_bound(order_.begin(), order_.end(), c, [&](std::size_t a, const std::pair<long, long>& v) { return cell(a) < v; });
          for (auto it = lo; it != order_.end() && cell(*it) == c; ++it) {
            const std::size_t q = *it;
            if (q <= k || std::hypot(xs_[q] - xs_[k], ys_[q] - ys_[k]) > join_) continue;
            const std::size_t a = find(k), b = find(q);
            if (a != b) parent_[std::max(a, b)] = std::min(a, b);
          }
        }
    }
    size_.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) ++size_[find(k)];
    std::size_t cracks = 0;
    for (std::size_t k = 0; k < n; ++k) cracks += (parent_[k] == k && size_[k] >= min_bonds_);
    return cracks;
  }

  double zone_width(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    sorted_.assign(v.begin(), v.end());
    std::sort(sorted_.begin(), sorted_.end());
    auto at = [&](double q) {  // linear interpolation between order statistics
      const double r = q * static_cast<double>(sorted_.size() - 1);
      const std::size_t k = static_cast<std::size_t>(r);
      const double f = r - static_cast<double>(k);
      return k + 1 < sorted_.size() ? sorted_[k] + f * (sorted_[k + 1] - sorted_[k]) : sorted_[k];
    };
    return at(0.95) - at(0.05);
  }

  int axis_;
  double join_;
  std::size_t min_bonds_;
  std::string where_;
  std::vector<std::size_t> matrix_, fiber_;
  std::vector<double> xs_, ys_, sorted_;
  std::vector<std::size_t> parent_, order_, size_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::analysis, "hpfrcc", "1.0.0", HpfrccAnalysis,
               "fibre-reinforced cement: broken matrix bonds, fibres intact / pulled out / ruptured, the fibres' "
               "share of the stress, crack count and crack-zone width")
