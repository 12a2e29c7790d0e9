// Observables of the wood specimens (docs/models/wood.md, Wittel et al. Fig. 14): how many walls
// each failure mechanism broke (peeling, cell-wall fracture in tension and in
// bending: the break causes of wood_peeling_wall), and the secant modulus σ/ε, so
// the stress–strain curve, the moduli and the mechanism mix of a run sit in one
// observables.csv. A wall broken by another law counts under broken_other.

#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"

namespace {

using fracdem::BreakCause;

class WoodAnalysis final : public fracdem::Analysis {
 public:
  explicit WoodAnalysis(const fracdem::Params&) {}
  static void describe(fracdem::Schema&) {}

  std::vector<std::string> columns() const override {
    return {"broken_peeling", "broken_wall_tension", "broken_wall_bending", "broken_other", "secant_modulus"};
  }

  void evaluate(const fracdem::World& w, const fracdem::Observables& kernel, double* out) override {
    double peel = 0, tension = 0, bending = 0, other = 0;
    for (const auto& e : w.breaks) {
      switch (e.cause) {
        case BreakCause::Peeling: peel += 1; break;
        case BreakCause::WallTension: tension += 1; break;
        case BreakCause::WallBending: bending += 1; break;
        default: other += 1;
      }
    }
    const double strain = kernel.get("strain");
    out[0] = peel, out[1] = tension, out[2] = bending, out[3] = other;
    out[4] = strain != 0.0 ? kernel.get("stress") / strain : 0.0;
  }
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::analysis, "wood", "1.0.0", WoodAnalysis,
               "wood specimens: walls broken per mechanism (peeling, wall tension, wall bending) and the secant modulus")
