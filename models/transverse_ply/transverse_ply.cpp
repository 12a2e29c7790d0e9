// Transverse ply model (docs/models/transverse_ply.md, Wittel et al. "Transverse Ply
// Cracking", Fig. 6): fibres perpendicular to the plane as equal disks on an
// equilateral triangular lattice of spacing s, radius from the fibre volume
// fraction,
// r_f = s √(v_f √3 / (2π)) (Wittel et al. Eq. 11). Two rails, the stiff sub-laminates,
// continue the lattice by one site below and one above every column of the ply;
// a loading stretches them and they load the ply through the interface springs
// between them and the outer fibres.
//
// Orientation: one lattice direction runs across the thickness (y). Columns c sit
// at x = c s √3/2, site k of a column at y = (k + (c odd)/2) s. Under tension
// along x the bonds at ±30° to x take 3/4 of the strain and the bonds along y
// none, so a transverse crack cuts one set of equally loaded bonds, each sharing
// a node with the next: a sharp crack that the segmentation analysis sees as one
// cluster. (With rows along x the bonds along the load take the whole strain and
// break first, but cutting them does not separate the ply: the ±60° bonds still
// hold it, and the damage spreads out before any crack crosses the thickness.)
//
// Bond families: "bulk" (fibre–fibre nearest neighbours) and "interface" (fibre–
// rail). Rails carry no bonds among themselves: a loading prescribes them.
// Particle groups (scene selectors {name: ...}): rails, rail_bottom, rail_top,
// ply, bottom_row, top_row (the fibres next to the interfaces).

#include <cmath>
#include <vector>

#include "fracdem/plugin.hpp"
#include "transverse_ply_groups.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
namespace tp = fracdem::transverse_ply;

class TransversePly final : public fracdem::Generator {
 public:
  explicit TransversePly(const fracdem::Params& p)
      : nx_(p.integer("nx")), ny_(p.integer("ny")), s_(p.number("spacing")), density_(p.number("density")),
        vf_(p.number("fibre_fraction")) {}

  static void describe(fracdem::Schema& s) {
    s.integer("nx").min(2).max(1e7).required().doc("fibre columns along the ply (length n_x s √3/2)");
    s.integer("ny").min(2).max(1e5).required().doc("fibres across the ply thickness (n_y s)");
    s.number("spacing").unit("m").positive().required().doc("lattice spacing s (distance of neighbouring fibres)");
    s.number("fibre_fraction").unit("1").positive().max(kPi / (2 * std::sqrt(3.0))).required().doc(
        "fibre volume fraction v_f (Wittel et al. Eq. 11), sets the fibre radius");
    s.number("density").unit("kg/m^3").positive().required().doc("mass density of the fibres (mass ρ π r_f² per unit thickness)");
  }

  void generate(std::uint64_t, fracdem::GeneratedModel& m) override {
    const long nx = nx_, ny = ny_;
    const double pitch = s_ * std::sqrt(3.0) / 2, r = s_ * std::sqrt(vf_ * std::sqrt(3.0) / (2 * kPi));
    const double mass = density_ * kPi * r * r;
    // Sites (c, k): fibres c = 0 .. nx-1, k = 0 .. ny-1; rails k = -1 and k = ny,
    // c = -1 .. nx (one column beyond each end, so the end fibres are held alike).
    auto index = [&](long c, long k) { return static_cast<std::size_t>((c + 1) * (ny + 2) + (k + 1)); };
    auto rail = [&](long k) { return k < 0 || k >= ny; };
    auto exists = [&](long c, long k) {
      if (k < -1 || k > ny || c < -1 || c > nx) return false;
      return rail(k) || (c >= 0 && c < nx);
    };
    std::vector<std::int64_t> id(static_cast<std::size_t>((nx + 2) * (ny + 2)), -1);
    std::size_t count = 0;
    for (long c = -1; c <= nx; ++c)
      for (long k = -1; k <= ny; ++k)
        if (exists(c, k)) id[index(c, k)] = static_cast<std::int64_t>(count++);
    auto& P = m.particles;
    P.has_rotations = true;  // disks have a moment of inertia; the kernel drops it if nothing needs it
    P.resize(count);
    auto odd = [](long c) { return ((c % 2) + 2) % 2 == 1; };
    for (long c = -1; c <= nx; ++c)
      for (long k = -1; k <= ny; ++k) {
        if (!exists(c, k)) continue;
        const auto p = static_cast<std::size_t>(id[index(c, k)]);
        P.x[p] = static_cast<double>(c) * pitch;
        P.y[p] = (static_cast<double>(k) + (odd(c) ? 0.5 : 0.0)) * s_;
        P.radius[p] = r;
        P.mass[p] = mass;
        P.inertia[p] = 0.5 * mass * r * r;  // solid disk
        std::uint32_t g = 0;
        if (k < 0) g = tp::kRails | tp::kRailBottom;
        else if (k >= ny) g = tp::kRails | tp::kRailTop;
        else g = tp::kPly | (k == 0 ? tp::kBottomRow : 0u) | (k == ny - 1 ? tp::kTopRow : 0u);
        P.group[p] = g;
      }
    m.group_names = tp::group_names();
    m.families = {"bulk", "interface"};
    m.bonds.reserve(3 * count);
    auto link = [&](long c, long k, long c2, long k2) {
      if (!exists(c2, k2) || (rail(k) && rail(k2))) return;
      const std::uint16_t fam = (rail(k) || rail(k2)) ? 1 : 0;
      m.bonds.push_back({static_cast<std::uint32_t>(id[index(c, k)]), static_cast<std::uint32_t>(id[index(c2, k2)]), fam});
    };
    for (long c = -1; c <= nx; ++c)
      for (long k = -1; k <= ny; ++k) {
        if (!exists(c, k)) continue;
        link(c, k, c, k + 1);  // along y
        // To the next column: an even column sees it shifted up by s/2 (sites k
        // and k-1 are the neighbours), an odd one shifted down (k and k+1).
        link(c, k, c + 1, k);
        link(c, k, c + 1, odd(c) ? k + 1 : k - 1);
      }
    m.section_x = static_cast<double>(ny) * s_;  // ply thickness: the section a stress in x acts on
    m.section_y = static_cast<double>(nx) * pitch;
  }

 private:
 public:
  Size estimate() const override {
    const double n = double(nx_) * double(ny_), rails = 2.0 * double(nx_ + 2);
    return {n + rails, 3.0 * n + 2.0 * rails, 0};
  }

 private:
  std::int64_t nx_, ny_;
  double s_, density_, vf_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "transverse_ply", "1.0.0", TransversePly,
               "transverse ply: triangular fibre lattice between two rails joined by interface springs, "
               "docs/models/transverse_ply.md")
