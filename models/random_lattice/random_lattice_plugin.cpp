// Generator random_lattice: the vectorizable random lattice of Moukarzel & Herrmann
// (docs/physics.md "Random lattice of Voronoi polygons") on its own, polygonal
// Voronoi cells joined along the square or triangular lattice by bonds of family
// "lattice" whose widths are the common sides of the cells; construction in
// random_lattice.cpp. The scene seed draws the points.

#include "fracdem/plugin.hpp"
#include "random_lattice.hpp"

namespace {

class RandomLattice final : public fracdem::Generator {
 public:
  explicit RandomLattice(const fracdem::Params& p) : spec_(fracdem::random_lattice::spec_from(p)) {}

  static void describe(fracdem::Schema& s) { fracdem::random_lattice::describe(s); }

  void generate(std::uint64_t seed, fracdem::GeneratedModel& m) override {
    m.families.clear();
    m.bonds.clear();
    fracdem::random_lattice::generate(spec_, seed, m, "lattice");
  }

  Size estimate() const override {
    const double n = double(spec_.nx) * double(spec_.ny);
    return {n, (spec_.hexagonal ? 3.0 : 2.0) * n, (spec_.hexagonal ? 6.0 : 4.0) * n * 1.5};
  }

 private:
  fracdem::random_lattice::Spec spec_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "random_lattice", "1.0.0", RandomLattice,
               "vectorizable random lattice (Moukarzel & Herrmann): Voronoi cells of one random point per square or "
               "hexagonal lattice site, bonded along the lattice with the common side as width (family lattice), "
               "optional notches")
