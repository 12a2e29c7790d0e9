// Energy criterion (docs/physics.md "Energy criterion"): an element breaks
// once the elastic energy it stores reaches its threshold,
//   U_b ≥ U_max,
// with U_b from the bond law itself (BondLaw::bond_energies: ½ k Δl² for a
// central spring, Wittel et al. Eq. 1; the stretching, bending and coupling terms of
// Wittel et al. Eqs. 2–3 for a Timoshenko beam), so the criterion weighs stretching and
// bending by the energy each stores, with no cut-off between them. For a
// central spring it is a strain rule with ε_c = √(2 U_max / k) / l0. Thresholds
// per element, constant or Weibull (Wittel et al. Eq. 7), from the counter-based
// generator keyed on (seed, element id) on this law's own stream.

#include <stdexcept>
#include <string>

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/random.hpp"

namespace {

class EnergyThreshold final : public fracdem::FractureLaw {
 public:
  explicit EnergyThreshold(const fracdem::Params& p) : u_max_(p.distribution("energy_max")), where_(p.where()) {
    if (p.has("family")) family_ = p.string("family");
  }

  static void describe(fracdem::Schema& s) {
    s.distribution("energy_max").unit("J").positive().required().doc(
        "elastic energy U_max an element stores when it breaks (per unit thickness; constant or Weibull)");
    s.string("family").doc(
        "only the bonds of this generated family (the bond block with this 'family:'); default: every bond table");
  }

  // The kernel fills BondTable::energy before stage V for this law.
  fracdem::Needs needs() const override {
    fracdem::Needs n;
    n.bond_energies = true;
    return n;
  }

  void init(fracdem::World& w) override {
    const std::uint64_t stream = w.random_streams.claim("energy_threshold/energy_max", "fracture/energy_threshold");
    cause_ = w.break_causes.declare("energy", {188, 189, 34}, "fracture/energy_threshold");
    tables_.assign(w.bonds.size(), {});
    std::size_t taken = 0;
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      const auto& tab = w.bonds[t];
      if (!family_.empty() && tab.family != family_) continue;
      ++taken;
      auto& th = tables_[t];
      th.active = true;
      th.u_max.resize(tab.size());
      th.flag.assign(tab.size(), 0);
      fracdem::parallel_for(static_cast<long>(tab.size()),
                            [&](long b) { th.u_max[b] = fracdem::draw(u_max_, w.seed, tab.id[b], stream); });
    }
    if (!family_.empty() && taken == 0) {
      std::string fams;
      for (const auto& tab : w.bonds) fams += (fams.empty() ? "" : ", ") + (tab.family.empty() ? "(all)" : tab.family);
      throw std::runtime_error(where_ + ".family: no bond block takes family '" + family_ +
                               "'; the bond tables' families are: " + fams);
    }
  }

  std::size_t check(fracdem::World& w) override {
    std::size_t total = 0;
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      auto& th = tables_[t];
      if (!th.active) continue;
      const auto& tab = w.bonds[t];
      const double *u = tab.energy.data(), *u_max = th.u_max.data();
      const std::uint8_t* broken = tab.broken.data();
      std::uint8_t* flag = th.flag.data();
      // Decide in parallel (each bond its own flag), record serially in bond order.
      const long m = static_cast<long>(tab.size());
      const long count = fracdem::parallel_count(m, [=](long b) {
        const std::uint8_t f = (broken[b] == 0) & (u[b] >= u_max[b]);
        flag[b] = f;
        return static_cast<long>(f);
      });
      if (count == 0) continue;
      for (long b = 0; b < m; ++b)
        if (flag[b]) w.break_bond(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(b), cause_);
      total += static_cast<std::size_t>(count);
    }
    return total;
  }

 private:
  struct Thresholds {
    bool active = false;  // this law checks the table
    std::vector<double> u_max;
    std::vector<std::uint8_t> flag;
  };
  fracdem::Distribution u_max_;
  std::string where_, family_;
  fracdem::BreakCause cause_ = fracdem::BreakCause::Other;
  std::vector<Thresholds> tables_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::fracture, "energy_threshold", "1.0.0", EnergyThreshold,
               "energy criterion U_b >= U_max with the bond law's own energy per element, docs/physics.md")
