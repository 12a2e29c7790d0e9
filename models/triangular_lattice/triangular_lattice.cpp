// Triangular lattice of equal disks with nearest-neighbour bonds (Wittel et al. Eq. 11,
// docs/physics.md "Fibre radius from the volume fraction"): spacing s, rows offset
// by s/2, row pitch s √3/2.
// Fibre radius from the fibre volume fraction, r_f = s √(v_f √3 / (2π)).
// Each particle is a fibre: mass = density π r_f² per unit thickness.

#include <cmath>

#include "fracdem/plugin.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

class TriangularLattice final : public fracdem::Generator {
 public:
  explicit TriangularLattice(const fracdem::Params& p)
      : nx_(p.integer("nx")), ny_(p.integer("ny")), s_(p.number("spacing")), density_(p.number("density")) {
    if (p.has("fibre_fraction")) {
      const double vf = p.number("fibre_fraction");
      r_ = s_ * std::sqrt(vf * std::sqrt(3.0) / (2 * kPi));
    } else {
      r_ = p.number("radius");
    }
  }

  static void describe(fracdem::Schema& s) {
    s.integer("nx").min(2).max(1e8).required().doc("particles per row");
    s.integer("ny").min(1).max(1e8).required().doc("number of rows");
    s.number("spacing").unit("m").positive().required().doc("lattice spacing s (distance of neighbours)");
    s.number("fibre_fraction").unit("1").positive().max(kPi / (2 * std::sqrt(3.0))).doc(
        "fibre volume fraction v_f (Wittel et al. Eq. 11), sets the radius; or give radius");
    s.number("radius").unit("m").positive().doc("particle radius; or give fibre_fraction");
    s.exactly_one_of({"fibre_fraction", "radius"});
    s.number("density").unit("kg/m^3").positive().required().doc("mass density of the particles");
  }

  void generate(std::uint64_t, fracdem::GeneratedModel& m) override {
    const std::size_t nx = static_cast<std::size_t>(nx_), ny = static_cast<std::size_t>(ny_);
    const double pitch = s_ * std::sqrt(3.0) / 2;
    auto& P = m.particles;
    P.has_rotations = true;  // disks have a moment of inertia; the kernel drops it if unused
    P.resize(nx * ny);
    const double mass = density_ * kPi * r_ * r_;
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t p = j * nx + i;
        P.x[p] = i * s_ + (j % 2 ? 0.5 * s_ : 0.0);
        P.y[p] = j * pitch;
        P.radius[p] = r_;
        P.mass[p] = mass;
        P.inertia[p] = 0.5 * mass * r_ * r_;  // solid disk
      }
    m.families = {"lattice"};
    m.bonds.reserve(3 * nx * ny);
    auto id = [nx](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(j * nx + i); };
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        if (i + 1 < nx) m.bonds.push_back({id(i, j), id(i + 1, j), 0});
        if (j + 1 >= ny) continue;
        // Even rows see the row above shifted right by s/2: up-left is i-1, up-right i.
        // Odd rows are shifted themselves: up-left is i, up-right i+1.
        const long left = (j % 2) ? static_cast<long>(i) : static_cast<long>(i) - 1;
        const long right = left + 1;
        if (left >= 0) m.bonds.push_back({id(i, j), id(static_cast<std::size_t>(left), j + 1), 0});
        if (right < static_cast<long>(nx)) m.bonds.push_back({id(i, j), id(static_cast<std::size_t>(right), j + 1), 0});
      }
    m.section_x = ny * pitch;  // material extent perpendicular to x
    m.section_y = nx * s_;
  }

 private:
 public:
  Size estimate() const override { return {double(nx_) * double(ny_), 3.0 * double(nx_) * double(ny_), 0}; }

 private:
  std::int64_t nx_, ny_;
  double s_, density_, r_ = 0;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "triangular_lattice", "1.0.0", TriangularLattice,
               "triangular lattice of disks with nearest-neighbour bonds, docs/models/transverse_ply.md")
