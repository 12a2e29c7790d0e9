// Breaking rule of Wittel et al. Eq. 10 (docs/physics.md "Breaking rule"):
//   p = (ε⁺/ε_max)² + max(|φ_i|, |φ_j|)/θ_max ≥ 1 breaks the element, ε⁺ = max(ε, 0).
// Thresholds per element, constant or Weibull (Wittel et al. Eq. 7, docs/physics.md
// "Weibull thresholds"), drawn from the counter-based generator keyed on (seed,
// element id): independent of thread count and of the order bonds were created
// in.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fracdem/plugin.hpp"
#include "fracdem/random.hpp"
#include "fracdem/parallel.hpp"

namespace {

using fracdem::Distribution;
using fracdem::draw;

// Random streams, so ε_max and θ_max of one element are independent; claimed
// in init() (World::random_streams), which refuses a clash with another plugin.
constexpr std::uint64_t kStreamStrain = 0x5354524149ULL;    // "STRAI"
constexpr std::uint64_t kStreamRotation = 0x524f5441ULL;    // "ROTA"

class StrainRotation final : public fracdem::FractureLaw {
 public:
  explicit StrainRotation(const fracdem::Params& p)
      : eps_(p.distribution("eps_max")), factor_(p.number("strength_factor")), where_(p.where()) {
    if (p.has("theta_max")) theta_ = p.distribution("theta_max"), has_theta_ = true;
    if (p.has("family")) family_ = p.string("family");
  }

  static void describe(fracdem::Schema& s) {
    s.distribution("eps_max").unit("1").positive().required().doc(
        "tensile strain threshold ε_max per element (constant or Weibull)");
    s.distribution("theta_max").unit("rad").positive().doc(
        "end-rotation threshold θ_max per element; omit to break on strain only (always so for central springs)");
    s.string("family").doc(
        "only the bonds of this generated family (the bond block with this 'family:'); default: every bond table");
    s.number("strength_factor").unit("1").positive().fallback(1.0).doc(
        "multiplies every drawn threshold: an interface a_i times as strong as the bulk, with the same disorder");
  }

  void init(fracdem::World& w) override {
    w.random_streams.claim_number(kStreamStrain, "strain_rotation/eps_max", "fracture/strain_rotation");
    w.random_streams.claim_number(kStreamRotation, "strain_rotation/theta_max", "fracture/strain_rotation");
    tables_.assign(w.bonds.size(), {});
    std::size_t taken = 0;
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      const auto& tab = w.bonds[t];
      if (!family_.empty() && tab.family != family_) continue;
      ++taken;
      auto& th = tables_[t];
      th.active = true;
      th.inv_eps.resize(tab.size());
      th.inv_theta.assign(tab.size(), 0.0);
      th.flag.assign(tab.size(), 0);
      const long m = static_cast<long>(tab.size());
      fracdem::parallel_for(m, [&](long b) {
        th.inv_eps[b] = 1.0 / (factor_ * draw(eps_, w.seed, tab.id[b], kStreamStrain));
        if (has_theta_) th.inv_theta[b] = 1.0 / (factor_ * draw(theta_, w.seed, tab.id[b], kStreamRotation));
      });
    }
    if (!family_.empty() && taken == 0) {
      std::string fams;
      for (const auto& tab : w.bonds) fams += (fams.empty() ? "" : ", ") + (tab.family.empty() ? "(all)" : tab.family);
      throw std::runtime_error(where_ + ".family: no bond block takes family '" + family_ +
                               "'; the bond tables' families are: " + fams);
    }
  }

  // At load factor λ the rule reads a λ² + c λ ≥ 1 with a = (ε1⁺/ε_max)² and
  // c = max(|φ_i1|, |φ_j1|)/θ_max (c = 0 where check() uses the strain term
  // alone: no theta_max, or no rotations). Its positive root, written
  // λ* = 2 / (c + √(c² + 4a)) so that neither a → 0 nor c → 0 cancels, is 1/√a
  // with strain alone and 1/c with rotation alone. The cause is the one check()
  // gives at the threshold: strain or rotation when only that term is nonzero,
  // both when the two add up to 1.
  bool gives_critical_loads() const override { return true; }
  bool critical_load(const fracdem::World& w, std::uint32_t t, std::uint32_t b, double eps1, double phi_i1,
                     double phi_j1, double& lambda, fracdem::BreakCause& cause) const override {
    if (t >= tables_.size() || !tables_[t].active) return false;
    const auto& th = tables_[t];
    const bool rot = has_theta_ && !w.bonds[t].phi_i.empty();
    const double e = std::max(eps1, 0.0) * th.inv_eps[b];
    const double a = e * e, c = rot ? std::max(std::fabs(phi_i1), std::fabs(phi_j1)) * th.inv_theta[b] : 0.0;
    if (a == 0.0 && c == 0.0) {
      lambda = std::numeric_limits<double>::infinity();
      cause = fracdem::BreakCause::Strain;
      return true;
    }
    lambda = 2.0 / (c + std::sqrt(c * c + 4.0 * a));
    cause = c == 0.0 ? fracdem::BreakCause::Strain : a == 0.0 ? fracdem::BreakCause::Rotation : fracdem::BreakCause::Both;
    return true;
  }

  // Thresholds actually drawn, for tests and output.
  double eps_max(std::size_t table, std::size_t b) const { return 1.0 / tables_[table].inv_eps[b]; }

  std::size_t check(fracdem::World& w) override {
    std::size_t total = 0;
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      auto& tab = w.bonds[t];
      auto& th = tables_[t];
      if (!th.active) continue;
      const bool rot = has_theta_ && !tab.phi_i.empty();
      const long m = static_cast<long>(tab.size());
      const double* strain = tab.strain.data();
      const std::uint8_t* broken = tab.broken.data();
      const double* ie = th.inv_eps.data();
      const double* it = th.inv_theta.data();
      std::uint8_t* flag = th.flag.data();
      long count = 0;
      // Decide in parallel (each bond its own flag), record serially in bond order.
      if (!rot) {
        // Strain term only: (ε⁺/ε_max)² ≥ 1 is ε ≥ ε_max; compression never breaks.
        count = fracdem::parallel_count(m, [=](long b) {
          const std::uint8_t f = (broken[b] == 0) & (strain[b] * ie[b] >= 1.0);
          flag[b] = f;
          return static_cast<long>(f);
        });
      } else {
        const double* phi_i = tab.phi_i.data();
        const double* phi_j = tab.phi_j.data();
        count = fracdem::parallel_count(m, [=](long b) {
          const double e = std::max(strain[b], 0.0) * ie[b];
          const double ps = e * e;
          const double pr = std::max(std::fabs(phi_i[b]), std::fabs(phi_j[b])) * it[b];
          std::uint8_t f = 0;
          if (!broken[b] && ps + pr >= 1.0)
            // Cause: the term that alone reaches the threshold, or both together.
            f = ps >= 1.0 ? (pr >= 1.0 ? 3 : 1) : (pr >= 1.0 ? 2 : 3);
          flag[b] = f;
          return static_cast<long>(f != 0);
        });
      }
      if (count == 0) continue;
      for (long b = 0; b < m; ++b)
        if (flag[b]) w.break_bond(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(b),
                                  static_cast<fracdem::BreakCause>(flag[b]));
      total += static_cast<std::size_t>(count);
    }
    return total;
  }

 private:
  struct Thresholds {
    bool active = false;  // this law checks the table
    std::vector<double> inv_eps, inv_theta;
    std::vector<std::uint8_t> flag;
  };
  Distribution eps_, theta_;
  double factor_;
  std::string where_, family_;
  bool has_theta_ = false;
  std::vector<Thresholds> tables_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::fracture, "strain_rotation", "1.2.0", StrainRotation,
               "breaking rule (ε⁺/ε_max)² + max|φ|/θ_max ≥ 1, Wittel et al. Eq. 10, "
               "docs/physics.md \"Breaking rule\"")
