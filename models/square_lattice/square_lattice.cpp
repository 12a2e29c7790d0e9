// Square lattice of nodes with nearest-neighbour bonds (family "axis") and,
// on request, the diagonals of every cell (family "diagonal"), which make a
// central-spring lattice shear-stiff. ny = 1 gives a straight line of nodes:
// the beam cantilever. Each node carries the mass of its cell, density s²
// (unit thickness), and the moment of inertia of that square cell, m s²/6.

#include <cmath>

#include "fracdem/plugin.hpp"

namespace {

class SquareLattice final : public fracdem::Generator {
 public:
  explicit SquareLattice(const fracdem::Params& p)
      : nx_(p.integer("nx")), ny_(p.integer("ny")), s_(p.number("spacing")), density_(p.number("density")),
        radius_(p.has("radius") ? p.number("radius") : 0.5 * p.number("spacing")),
        diagonals_(p.boolean("diagonals")) {}

  static void describe(fracdem::Schema& s) {
    s.integer("nx").min(1).max(1e8).required().doc("nodes per row");
    s.integer("ny").min(1).max(1e8).required().doc("number of rows (1: a straight chain along x)");
    s.number("spacing").unit("m").positive().required().doc("lattice spacing s");
    s.number("density").unit("kg/m^3").positive().required().doc("mass density: node mass = density s²");
    s.number("radius").unit("m").positive().doc("radius shown in the output (default s/2)");
    s.boolean("diagonals").fallback(false).doc("also bond the diagonals of every cell (family 'diagonal')");
  }

  void generate(std::uint64_t, fracdem::GeneratedModel& m) override {
    const std::size_t nx = static_cast<std::size_t>(nx_), ny = static_cast<std::size_t>(ny_);
    auto& P = m.particles;
    P.has_rotations = true;
    P.resize(nx * ny);
    const double mass = density_ * s_ * s_;
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t p = j * nx + i;
        P.x[p] = i * s_;
        P.y[p] = j * s_;
        P.radius[p] = radius_;
        P.mass[p] = mass;
        P.inertia[p] = mass * s_ * s_ / 6.0;
      }
    m.families = {"axis"};
    if (diagonals_) m.families.push_back("diagonal");
    auto id = [nx](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(j * nx + i); };
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        if (i + 1 < nx) m.bonds.push_back({id(i, j), id(i + 1, j), 0});
        if (j + 1 < ny) m.bonds.push_back({id(i, j), id(i, j + 1), 0});
        if (diagonals_ && i + 1 < nx && j + 1 < ny) {
          m.bonds.push_back({id(i, j), id(i + 1, j + 1), 1});
          m.bonds.push_back({id(i + 1, j), id(i, j + 1), 1});
        }
      }
    m.section_x = ny * s_;  // each row stands for a strip of height s
    m.section_y = nx * s_;
  }

 private:
 public:
  Size estimate() const override {
    const double n = double(nx_) * double(ny_);
    return {n, (diagonals_ ? 4.0 : 2.0) * n, 0};
  }

 private:
  std::int64_t nx_, ny_;
  double s_, density_, radius_;
  bool diagonals_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "square_lattice", "1.0.0", SquareLattice,
               "square lattice of nodes, nearest-neighbour (and diagonal) bonds")
