// Hexagonal honeycomb of nodes joined by walls (docs/models/wood.md; Gibson & Ashby,
// Cellular Solids, ch. 4): nx × ny cells with vertical walls of length h parallel
// to y and inclined walls of length l at the cell angle θ to x (Gibson–Ashby's X1
// along x). θ = 30°, h = l is the regular honeycomb; other θ and h/l give the
// general hexagonal cell (θ < 0: re-entrant) that wood needs.
//
// Layout, built on a node lattice so that no node or wall is made twice:
// zigzag rows r = 0..ny of inclined walls run along x, node k of row r at
//   x = k l cos θ,  y = r (h + l sin θ) + (k + r even ? l sin θ : 0)
// ("up" nodes where k + r is even; below the others when θ < 0). A vertical wall joins the up node (k, r)
// to the node (k, r + 1) above it. Cell (i, j) lies between zigzag rows j and
// j + 1, its left wall at column k = 2i + (j mod 2): odd rows of cells are
// shifted by l cos θ, as in every honeycomb. Nodes and walls used by no cell are
// not made. Bond families: "vertical" (length h, along y) and "inclined" (length l).
//
// Masses (unit thickness): the wall material is lumped into the nodes, each node
// taking half of every wall it ends, density × t × (wall length)/2 per wall (3 walls
// at an interior node). The moment of inertia is a choice, I = m l²/12 (the node's
// mass as a rod of length l about its centre): a lumped-mass network has no exact
// nodal inertia; this one keeps the rotational frequencies of the order of the
// translational ones, and static results do not depend on it.
//
// Sections (the material the network stands for, unit thickness): each zigzag row
// carries the load along x for a strip of height h + l sin θ, and the free zigzag
// rows at the bottom and top carry the same load as inner ones under uniform
// stress (the vertical walls they lose carry nothing under uniaxial σ_xx), so
// section_x = (ny + 1)(h + l sin θ), the nodes' height plus h. Along y each row
// is nx cells of width 2 l cos θ: section_y = 2 nx l cos θ (the free vertical
// edges carry about half a cell's share each; a relaxed 20 × 20 patch gives the
// modulus along y within 0.5 % of the periodic value with this section).

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

class HoneycombLattice final : public fracdem::Generator {
 public:
  explicit HoneycombLattice(const fracdem::Params& p)
      : nx_(p.integer("nx")), ny_(p.integer("ny")), l_(p.number("wall_length")),
        theta_(p.number("angle") * kPi / 180.0), h_(p.number("height_ratio") * p.number("wall_length")),
        density_(p.number("density")), t_(p.number("wall_width")),
        radius_(p.has("radius") ? p.number("radius") : p.number("wall_width")) {
    if (!(h_ + 2 * l_ * std::sin(theta_) > 0)) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "angle %g° with height_ratio %g closes the cell (needs h/l + 2 sin θ > 0)",
                    p.number("angle"), p.number("height_ratio"));
      throw std::runtime_error(msg);
    }
  }

  static void describe(fracdem::Schema& s) {
    s.integer("nx").min(1).max(1e7).required().doc("cells along x");
    s.integer("ny").min(1).max(1e7).required().doc("rows of cells along y");
    s.number("wall_length").unit("m").positive().required().doc("length l of the inclined walls");
    s.number("angle").unit("deg").min(-90, true).max(90, true).fallback(30.0).doc(
        "cell angle θ of the inclined walls to x (30: regular honeycomb; negative: re-entrant)");
    s.number("height_ratio").unit("1").positive().fallback(1.0).doc(
        "h/l, length of the vertical walls (along y) over wall_length (1: regular honeycomb)");
    s.number("density").unit("kg/m^3").positive().required().doc(
        "density of the wall material: a node gets density × wall_width × half of each of its walls");
    s.number("wall_width").unit("m").positive().required().doc(
        "wall width t, for the node masses (the bond laws take their own width)");
    s.number("radius").unit("m").positive().doc("radius shown in the output (default wall_width)");
  }

  void generate(std::uint64_t, fracdem::GeneratedModel& m) override {
    const std::size_t nx = static_cast<std::size_t>(nx_), ny = static_cast<std::size_t>(ny_);
    const std::size_t ncol = 2 * nx + 2, nrow = ny + 1;  // node lattice: columns 0..2nx+1, rows 0..ny
    const double c = l_ * std::cos(theta_), s = l_ * std::sin(theta_), pitch = h_ + s;
    auto site = [ncol](std::size_t k, std::size_t r) { return r * ncol + k; };

    // Mark the nodes and walls the cells use; a wall is keyed on its lower-left end:
    // inclined (k, r)–(k + 1, r), vertical (k, r)–(k, r + 1).
    std::vector<std::uint8_t> used(ncol * nrow, 0), inclined(ncol * nrow, 0), vertical(ncol * nrow, 0);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t k = 2 * i + (j % 2);
        for (std::size_t d = 0; d < 3; ++d) used[site(k + d, j)] = used[site(k + d, j + 1)] = 1;
        for (std::size_t d = 0; d < 2; ++d) inclined[site(k + d, j)] = inclined[site(k + d, j + 1)] = 1;
        vertical[site(k, j)] = vertical[site(k + 2, j)] = 1;
      }

    std::vector<std::uint32_t> id(ncol * nrow, 0);
    std::size_t n = 0;
    for (std::size_t q = 0; q < used.size(); ++q)
      if (used[q]) id[q] = static_cast<std::uint32_t>(n++);

    auto& P = m.particles;
    P.has_rotations = true;
    P.resize(n);
    for (std::size_t r = 0; r < nrow; ++r)
      for (std::size_t k = 0; k < ncol; ++k) {
        if (!used[site(k, r)]) continue;
        const std::uint32_t p = id[site(k, r)];
        P.x[p] = k * c;
        P.y[p] = r * pitch + ((k + r) % 2 == 0 ? s : 0.0);
        P.radius[p] = radius_;
        P.mass[p] = 0.0;
      }

    m.families = {"vertical", "inclined"};
    const double half_v = 0.5 * density_ * t_ * h_, half_i = 0.5 * density_ * t_ * l_;
    for (std::size_t r = 0; r < nrow; ++r)
      for (std::size_t k = 0; k < ncol; ++k) {
        const std::size_t q = site(k, r);
        if (inclined[q]) {
          const std::uint32_t a = id[q], b = id[site(k + 1, r)];
          m.bonds.push_back({a, b, 1});
          P.mass[a] += half_i;
          P.mass[b] += half_i;
        }
        if (vertical[q]) {
          const std::uint32_t a = id[q], b = id[site(k, r + 1)];
          m.bonds.push_back({a, b, 0});
          P.mass[a] += half_v;
          P.mass[b] += half_v;
        }
      }
    for (std::size_t p = 0; p < n; ++p) P.inertia[p] = P.mass[p] * l_ * l_ / 12.0;

    m.section_x = static_cast<double>(ny + 1) * pitch;
    m.section_y = static_cast<double>(nx) * 2 * c;
  }

 private:
 public:
  Size estimate() const override {
    const double cells = double(nx_ + 1) * double(ny_ + 1);
    return {2.0 * cells, 3.0 * cells, 0};
  }

 private:
  std::int64_t nx_, ny_;
  double l_, theta_, h_, density_, t_, radius_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "honeycomb_lattice", "1.0.0", HoneycombLattice,
               "hexagonal honeycomb of nodes and walls (vertical / inclined families), docs/models/wood.md")
