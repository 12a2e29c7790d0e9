// The damage of a bond network, an analysis written outside the fracdem tree.
// Two columns on every observation (observables.csv and everything else that
// reads observables):
//   bond_damage     D = N_broken / N, the broken fraction of the bonds (of all
//                   bond tables, or of one family): the scalar damage variable
//                   of continuum damage mechanics read off the lattice; with
//                   E(D) ≈ (1 − D) E0 for small D in a random lattice.
//   bond_max_strain max(0, ε_b) over the intact bonds, ε_b = (l − l0)/l0: how
//                   far the most stretched bond is from its threshold (0 when
//                   none is stretched or all are broken).
//
// The contract (fracdem/plugin.hpp, Analysis): columns() are fixed once init()
// has run; evaluate() reads the world (and the kernel's observables of the same
// moment) and writes exactly columns().size() values. It runs on observation
// steps and whenever a program asks for observables, so it must be a function
// of the state alone; state it accumulated (a crack list) would be saved and
// restored in checkpoints, this one has none. The kernel calls it from one
// thread; loops over bonds may use fracdem::parallel_count / parallel_max,
// whose results do not depend on the team.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"

namespace {

class BondDamage final : public fracdem::Analysis {
 public:
  explicit BondDamage(const fracdem::Params& p) : where_(p.where()) {
    if (p.has("family")) family_ = p.string("family");
  }

  static void describe(fracdem::Schema& s) {
    s.string("family").doc("only the bonds of this generated family; default: every bond table");
  }

  void init(const fracdem::World& w) override {
    tables_.clear();
    for (std::size_t t = 0; t < w.bonds.size(); ++t)
      if (family_.empty() || w.bonds[t].family == family_) tables_.push_back(t), total_ += w.bonds[t].size();
    if (total_ == 0)
      throw std::runtime_error(where_ + ": no bonds to watch" +
                               (family_.empty() ? std::string(" (the model has none)") : " in family '" + family_ + "'"));
  }

  std::vector<std::string> columns() const override { return {"bond_damage", "bond_max_strain"}; }

  void evaluate(const fracdem::World& w, const fracdem::Observables&, double* out) override {
    long broken = 0;
    double max_strain = 0;
    for (std::size_t t : tables_) {
      const fracdem::BondTable& tab = w.bonds[t];
      const std::uint8_t* b = tab.broken.data();
      const double* e = tab.strain.data();
      const long m = static_cast<long>(tab.size());
      broken += fracdem::parallel_count(m, [=](long k) { return static_cast<long>(b[k] != 0); });
      max_strain = fracdem::parallel_max(m, max_strain, [=](long k) { return b[k] ? 0.0 : e[k]; });
    }
    out[0] = static_cast<double>(broken) / static_cast<double>(total_);
    out[1] = max_strain;
  }

 private:
  std::string where_, family_;
  std::vector<std::size_t> tables_;
  std::size_t total_ = 0;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::analysis, "bond_damage", "1.0.0", BondDamage,
               "broken fraction of the bonds and largest intact strain (out-of-tree example)")
