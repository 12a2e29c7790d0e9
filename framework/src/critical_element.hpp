#pragma once
// The most critical intact element (docs/physics.md "One break at a time"):
// the smallest critical load factor λ* over every intact bond and fracture
// law (FractureLaw::critical_load), the first in table and bond order on a
// tie. One search for both users of the rule: one_break on the linear
// response per unit load, FIRE's most_critical rounds on the present strains.

#include <cstdint>
#include <limits>
#include <vector>

#include "fracdem/plugin.hpp"
#include "fracdem/world.hpp"

namespace fracdem {

struct CriticalElement {
  double lambda;  // bound (no element below it) when none was found
  std::uint32_t table, bond;
  BreakCause cause;
};

// response(t, b, eps, phi_i, phi_j) gives bond b of table t's strain and end
// rotations the factor applies to. Only factors below `bound` count.
template <class Response>
CriticalElement most_critical_element(const World& w, const std::vector<FractureLaw*>& laws, double bound,
                                      Response&& response) {
  CriticalElement best{bound, 0, 0, BreakCause::Strain};
  for (std::uint32_t t = 0; t < w.bonds.size(); ++t) {
    const auto& tab = w.bonds[t];
    for (std::uint32_t b = 0; b < tab.size(); ++b) {
      if (tab.broken[b]) continue;
      double eps, pi, pj;
      response(t, b, eps, pi, pj);
      for (const FractureLaw* f : laws) {
        double lambda;
        BreakCause cause;
        // Strictly smaller: the first in table and bond order wins a tie.
        if (f->critical_load(w, t, b, eps, pi, pj, lambda, cause) && lambda < best.lambda)
          best = CriticalElement{lambda, t, b, cause};
      }
    }
  }
  return best;
}

}  // namespace fracdem
