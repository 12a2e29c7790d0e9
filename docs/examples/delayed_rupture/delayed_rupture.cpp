// Delayed (creep) rupture of bonds, a fracture rule written outside the fracdem
// tree. A bond stretched beyond its threshold strain ε_c accumulates damage
//   dD/dt = (ε/ε_c − 1) / τ   while ε > ε_c,   0 otherwise,
// and breaks when D reaches 1. Under a constant strain ε > ε_c it lasts
//   t_f = τ / (ε/ε_c − 1),
// so the strength depends on the loading rate: a bond loaded fast overshoots
// ε_c before it breaks, one held just above ε_c breaks late (static fatigue of
// glass fibres, creep rupture of wood). D is integrated explicitly with the
// step, D ← D + Δt (ε/ε_c − 1)/τ, after each accepted step. ε_c is a constant
// or Weibull distributed per bond (a fibre-bundle creep model), drawn in init()
// keyed on (seed, bond id, stream), the stream claimed by name from the
// scene's registry (fracdem/random_streams.hpp): the same on any thread count
// and when a restart rebuilds the scene, so the thresholds need not be saved.
// Its breaks have their own cause, "creep" (fracdem/break_causes.hpp), which
// breaks.csv and the VTK frames name.
//
// The contract (fracdem/plugin.hpp, FractureLaw): check() runs after every
// accepted step (never for rejected steps of an adaptive integrator), reads the
// strains the bond laws wrote, and ends bonds with World::break_bond, serially
// and in bond order, so breaks.csv and the kernel's record are the same on any
// number of threads (the decision runs in parallel, each bond its own flag).
// D changes during the run: save() and restore() carry it through checkpoints.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/random.hpp"

namespace {

class DelayedRupture final : public fracdem::FractureLaw {
 public:
  explicit DelayedRupture(const fracdem::Params& p)
      : eps_c_(p.distribution("eps_c")), tau_(p.number("tau")), where_(p.where()) {
    if (p.has("family")) family_ = p.string("family");
  }

  static void describe(fracdem::Schema& s) {
    s.distribution("eps_c").unit("1").positive().required().doc(
        "threshold strain ε_c above which damage accumulates, per bond (constant or Weibull)");
    s.number("tau").unit("s").positive().required().doc(
        "time scale τ: at the strain 2 ε_c a bond lasts τ, at ε generally τ / (ε/ε_c − 1)");
    s.string("family").doc("only the bonds of this generated family; default: every bond table");
  }

  void init(fracdem::World& w) override {
    const std::uint64_t stream = w.random_streams.claim("delayed_rupture/eps_c", "fracture/delayed_rupture");
    cause_ = w.break_causes.declare("creep", {200, 120, 40}, "fracture/delayed_rupture");
    damage_.assign(w.bonds.size(), {});
    inv_eps_c_.assign(w.bonds.size(), {});
    flag_.assign(w.bonds.size(), {});
    bool any = false;
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      if (!family_.empty() && w.bonds[t].family != family_) continue;
      const fracdem::BondTable& tab = w.bonds[t];
      damage_[t].assign(tab.size(), 0.0);
      flag_[t].assign(tab.size(), 0);
      inv_eps_c_[t].resize(tab.size());
      for (std::size_t b = 0; b < tab.size(); ++b)
        inv_eps_c_[t][b] = 1.0 / fracdem::draw(eps_c_, w.seed, tab.id[b], stream);
      any = true;
    }
    if (!family_.empty() && !any)
      throw std::runtime_error(where_ + ".family: no bond table has the family '" + family_ + "'");
  }

  std::size_t check(fracdem::World& w) override {
    std::size_t total = 0;
    const double rate = w.dt / tau_;
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      if (damage_[t].empty()) continue;  // a table of another family (or none)
      fracdem::BondTable& tab = w.bonds[t];
      const double* strain = tab.strain.data();
      const std::uint8_t* broken = tab.broken.data();
      const double* inv_c = inv_eps_c_[t].data();
      double* D = damage_[t].data();
      std::uint8_t* flag = flag_[t].data();
      const long count = fracdem::parallel_count(static_cast<long>(tab.size()), [=](long b) {
        const double over = strain[b] * inv_c[b] - 1.0;
        if (!broken[b] && over > 0) D[b] += rate * over;
        flag[b] = !broken[b] && D[b] >= 1.0;
        return static_cast<long>(flag[b]);
      });
      if (count == 0) continue;
      for (std::size_t b = 0; b < tab.size(); ++b)
        if (flag[b]) w.break_bond(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(b), cause_);
      total += static_cast<std::size_t>(count);
    }
    return total;
  }

  // The damage of every bond this rule watches, one array per bond table.
  void save(fracdem::CheckpointWriter& out) const override {
    for (std::size_t t = 0; t < damage_.size(); ++t)
      if (!damage_[t].empty()) out.put("damage[" + std::to_string(t) + "]", damage_[t]);
  }
  void restore(const fracdem::CheckpointReader& in) override {
    for (std::size_t t = 0; t < damage_.size(); ++t)
      if (!damage_[t].empty())
        in.get("damage[" + std::to_string(t) + "]", damage_[t], static_cast<long long>(damage_[t].size()));
  }

 private:
  fracdem::Distribution eps_c_;
  double tau_;
  fracdem::BreakCause cause_{};
  std::string where_, family_;
  std::vector<std::vector<double>> damage_;     // per table, per bond; empty: not watched
  std::vector<std::vector<double>> inv_eps_c_;  // 1/ε_c per bond, drawn in init()
  std::vector<std::vector<std::uint8_t>> flag_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::fracture, "delayed_rupture", "1.0.0", DelayedRupture,
               "creep rupture: damage dD/dt = (ε/ε_c − 1)/τ above ε_c, break at D = 1 (out-of-tree example)")
