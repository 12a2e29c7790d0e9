// Spruce wood in the RT plane (docs/models/wood.md; Wittel et al. "Anisotropic Degradation of
// Wood", Eqs. 13–14, Figs. 12–14): hexagonal cells whose walls are beams, the mass
// lumped into the nodes, across as many year rings as the specimen spans.
//
// Anatomy: softwood tracheids stand in radial files. Within a file consecutive cells
// share a tangential wall (along T); neighbouring files share a radial wall (along
// R) and are shifted by half a cell along R, so the tangential walls are staggered
// and the radial walls zigzag slightly (Gibson & Ashby, Cellular Solids, ch. 10).
// This is the honeycomb with its zigzag rows along R: straight radial walls carry a
// load along R by stretching, a load along T bends them, which makes E_R > E_T.
//
// Lattice frame: R along x', T along y'. Node k of zigzag z (the radial wall between
// files z − 1 and z) at x' = X_k, y' = z l_T + (k + z even ? s : 0): X_k the half-cell
// boundaries of ring_layout.hpp repeated ring after ring, s = (l_T/2) tan θ the zigzag
// amplitude (θ the cell angle of a cell with l_R = l_T; a cell of radial size l_R has
// tan θ' = s / (l_R/2)). A tangential wall joins the up node (k, z) to (k, z + 1), of
// length h = l_T − s. Cell (i, j) of file j spans the columns k .. k + 2 with
// k = 2i + (j mod 2): a FileCell (cell_wall.hpp) of halves c1 = X_{k+1} − X_k,
// c2 = X_{k+2} − X_{k+1}. Its density is Eq. 13 at the normalised position of its
// centre, its wall width t the smaller root of its exact solid-fraction equation.
//
// Specimen: the rectangle [0, width] × [0, height], the load axis along x. The
// lattice is turned about the rectangle's centre so that R makes the angle
// radial_angle with x (RT: 0, load along R; TR: 90, load along T; RT45: 45); at 0 the
// frames coincide and a ring starts at x = 0 (shifted by ring_offset rings). A cell is
// kept when its centre lies in the rectangle and outside the notch (a slot
// notch_width wide, notch_depth deep from the top edge at mid-width).
//
// Walls: families "radial" (the zigzag walls along R) and "tangential" (the walls
// along T, the ones that peel off). Each cell owns t/2 of each of its six walls; a
// wall's width is the sum of its two cells' shares (a double wall of two cells of
// different density gets (t_a + t_b)/2), so every cell keeps exactly the solid
// fraction its density asks for. A wall on the outline keeps the share of the cell
// outside too: cutting a specimen opens the outer cells' lumens, not the double walls. Masses: each cell's solid
// ρ_c f A (= ρ* A, unit thickness) in equal sixths to its corners. Inertia m L²/48 per
// node, L the larger cell size (a lumped-mass network has no exact nodal inertia;
// statics do not see it, and it keeps the rotational modes no faster than the axial).
//
// Sections: the rectangle, section_x = height and section_y = width (nominal stress
// over the full height, the notch included). Groups: left, right, bottom, top: nodes
// within grip_width of the extreme node positions along x (y).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"
#include "cell_wall.hpp"
#include "ring_layout.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
namespace wood = fracdem::wood;

long floor_div(long a, long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
long mod(long a, long b) { return a - b * floor_div(a, b); }

class Wood final : public fracdem::Generator {
 public:
  explicit Wood(const fracdem::Params& p)
      : width_(p.number("width")), height_(p.number("height")), alpha_(p.number("radial_angle") * kPi / 180.0),
        l_T_(p.number("tangential_size")), stagger_(0.5 * l_T_ * std::tan(p.number("cell_angle") * kPi / 180.0)),
        offset_(p.number("ring_offset")), rho_c_(p.number("wall_density")), notch_depth_(p.number("notch_depth")),
        notch_width_(p.has("notch_width") ? p.number("notch_width") : l_T_),
        grip_(p.has("grip_width") ? p.number("grip_width") : 0.0) {
    fracdem::wood::RingDensity rho;
    rho.rho_min = p.number("rho_min");
    rho.a = p.number("a");
    rho.b = p.number("b");
    rho.c = p.number("c");
    for (const auto& e : p.list("radial_size")) table_.x.push_back(e.number("x")), table_.size.push_back(e.number("size"));
    try {
      table_.check();
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(p.where() + ".radial_size: " + e.what());
    }
    try {
      ring_ = wood::make_ring(table_, static_cast<std::size_t>(p.integer("cells_per_ring")));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(p.where() + ".radial_size: " + e.what());
    }
    // The cell starting at each half of the ring (files alternate which halves start one).
    const long H = static_cast<long>(ring_.halves());
    const double W = ring_.width;
    auto X = [&](long k) { return floor_div(k, H) * W + ring_.boundary[mod(k, H)]; };
    for (long q = 0; q < H; ++q) {
      const wood::FileCell cell{l_T_, X(q + 1) - X(q), X(q + 2) - X(q + 1), stagger_};
      const wood::CellShape shape = cell.shape();
      CellType t;
      t.x = std::fmod(0.5 * (X(q) + X(q + 2)) / W, 1.0);
      t.area = shape.area;
      t.fraction = rho(t.x) / rho_c_;
      try {
        t.wall = wood::wall_width(shape, t.fraction);
      } catch (const std::invalid_argument& e) {
        char at[200];
        std::snprintf(at, sizeof at, ": the cell at x = %.4f of the ring (l_R = %.3g m, ρ* = %.4g kg/m³): ", t.x,
                      cell.c1 + cell.c2, rho(t.x));
        throw std::runtime_error(p.where() + at + e.what());
      }
      types_.push_back(t);
    }
    if (grip_ == 0.0) grip_ = 0.5 * std::max(l_T_, max_size());
  }

  static void describe(fracdem::Schema& s) {
    s.number("width").unit("m").positive().required().doc("specimen extent along x, the load axis");
    s.number("height").unit("m").positive().required().doc("specimen extent along y");
    s.number("radial_angle").unit("deg").min(-90).max(90).fallback(0.0).doc(
        "angle of the radial direction R to x: 0 RT (load along R), 90 TR (load along T), 45 RT45");
    s.number("tangential_size").unit("m").positive().fallback(30e-6).doc(
        "tangential cell size l_T (the files' pitch), constant across the ring");
    s.list("radial_size", [](fracdem::Schema& e) {
       e.number("x").unit("1").min(0).max(1).required().doc("normalised radial position in the ring");
       e.number("size").unit("m").positive().required().doc("radial cell size l_R there");
     }).required().doc("table of the radial cell size along the ring, interpolated linearly (Wittel et al. Fig. 12)");
    s.integer("cells_per_ring").min(1).max(100000).required().doc("cells of one radial file across a year ring");
    s.number("cell_angle").unit("deg").min(0, true).max(63, false).fallback(8.0).doc(
        "angle θ of the radial walls to R in a cell with l_R = l_T (zigzag amplitude s = (l_T/2) tan θ)");
    s.number("ring_offset").unit("1").fallback(0.0).doc("shifts the rings along R by this many ring widths");
    s.number("rho_min").unit("kg/m^3").positive().fallback(370.0).doc("ρ_min of Wittel et al. Eq. 13");
    s.number("a").unit("1").fallback(1.85).doc("a of Wittel et al. Eq. 13");
    s.number("b").unit("1").positive().fallback(0.2).doc("b of Wittel et al. Eq. 13");
    s.number("c").unit("1").fallback(-6.0).doc("c of Wittel et al. Eq. 13");
    s.number("wall_density").unit("kg/m^3").positive().fallback(1500.0).doc("cell-wall density ρ_c");
    s.number("notch_depth").unit("m").non_negative().fallback(0.0).doc(
        "depth of a slot cut from the top edge at mid-width (0: none)");
    s.number("notch_width").unit("m").positive().doc("width of the slot (default tangential_size)");
    s.number("grip_width").unit("m").positive().doc(
        "band at each edge that forms the groups left, right, bottom, top (default half the largest cell size)");
  }

  void generate(std::uint64_t, fracdem::GeneratedModel& m) override {
    const long H = static_cast<long>(ring_.halves());
    const double W = ring_.width, shift = offset_ * W, lt = l_T_, s = stagger_;
    const double cx = 0.5 * width_, cy = 0.5 * height_, ca = std::cos(alpha_), sa = std::sin(alpha_);
    // Lattice frame (x' along R, y' along T) → specimen: p = centre + R(α)(p' − centre).
    auto to_specimen = [&](double xp, double yp, double& x, double& y) {
      x = cx + ca * (xp - cx) - sa * (yp - cy);
      y = cy + sa * (xp - cx) + ca * (yp - cy);
    };
    auto X = [&](long k) { return floor_div(k, H) * W + ring_.boundary[mod(k, H)] - shift; };
    auto up = [](long k, long z) { return mod(k + z, 2) == 0; };

    // The lattice-frame box that covers the specimen, with a cell of margin.
    double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
    for (double u : {0.0, width_})
      for (double v : {0.0, height_}) {
        const double xp = cx + ca * (u - cx) + sa * (v - cy), yp = cy - sa * (u - cx) + ca * (v - cy);
        xlo = std::min(xlo, xp), xhi = std::max(xhi, xp), ylo = std::min(ylo, yp), yhi = std::max(yhi, yp);
      }
    long k0 = static_cast<long>(std::floor((xlo + shift) / W)) * H - 4;
    long k1 = k0;
    while (X(k1) < xhi + max_size()) ++k1;
    k1 += 4;
    const long j0 = static_cast<long>(std::floor(ylo / lt)) - 2, j1 = static_cast<long>(std::ceil(yhi / lt)) + 2;
    // Node lattice: columns k0 .. k1, zigzag rows z = j0 .. j1.
    const long ncol = k1 - k0 + 1, nrow = j1 - j0 + 1;
    auto site = [&](long k, long z) { return static_cast<std::size_t>((z - j0) * ncol + (k - k0)); };

    // Keep the cells whose centre lies in the specimen, outside the notch.
    struct Cell { long k, j; };
    std::vector<Cell> cells;
    for (long j = j0; j + 1 < j1; ++j)
      for (long k = k0 + mod(k0 + j, 2); k + 2 < k1; k += 2) {
        double x, y;
        to_specimen(0.5 * (X(k) + X(k + 2)), j * lt + 0.5 * (lt + s), x, y);
        if (x < 0 || x > width_ || y < 0 || y > height_) continue;
        if (notch_depth_ > 0 && y > height_ - notch_depth_ && std::fabs(x - cx) < 0.5 * notch_width_) continue;
        cells.push_back({k, j});
      }
    if (cells.empty())
      throw std::runtime_error("the specimen holds no cell: make width and height larger than a cell (" +
                               std::to_string(l_T_) + " m × " + std::to_string(max_size()) + " m)");

    // Wall shares and node masses. A wall is keyed on its lower-left node:
    // radial (k, z)–(k + 1, z) along the zigzag, tangential (k, z)–(k, z + 1).
    const std::size_t sites = static_cast<std::size_t>(ncol * nrow);
    std::vector<double> radial(sites, 0.0), tangential(sites, 0.0), mass(sites, 0.0);
    for (const Cell& q : cells) {
      const CellType& ct = types_[mod(q.k, H)];
      const double half = 0.5 * ct.wall, corner = rho_c_ * ct.fraction * ct.area / 6.0;
      tangential[site(q.k, q.j)] += half;
      tangential[site(q.k + 2, q.j)] += half;
      for (long z : {q.j, q.j + 1}) {
        radial[site(q.k, z)] += half;
        radial[site(q.k + 1, z)] += half;
        for (long d = 0; d < 3; ++d) mass[site(q.k + d, z)] += corner;
      }
    }
    // A wall on the outline is a whole double wall: the cut runs through the lumens of
    // the cells outside, so the outer cell's share stays (its mass is not counted:
    // it belongs to a cell outside the specimen, about 3 % of the mass, on the edges).
    std::vector<std::uint8_t> kept(sites, 0);
    for (const Cell& q : cells) kept[site(q.k, q.j)] = 1;
    auto is_kept = [&](long k, long j) { return k >= k0 && k <= k1 && j >= j0 && j <= j1 && kept[site(k, j)]; };
    auto outer = [&](long k, long) { return 0.5 * types_[mod(k, H)].wall; };  // j: which neighbour, same type
    for (const Cell& q : cells) {
      const long k = q.k, j = q.j;
      if (!is_kept(k - 2, j)) tangential[site(k, j)] += outer(k - 2, j);
      if (!is_kept(k + 2, j)) tangential[site(k + 2, j)] += outer(k + 2, j);
      if (!is_kept(k - 1, j - 1)) radial[site(k, j)] += outer(k - 1, j - 1);      // below, left half
      if (!is_kept(k + 1, j - 1)) radial[site(k + 1, j)] += outer(k + 1, j - 1);  // below, right half
      if (!is_kept(k - 1, j + 1)) radial[site(k, j + 1)] += outer(k - 1, j + 1);  // above, left half
      if (!is_kept(k + 1, j + 1)) radial[site(k + 1, j + 1)] += outer(k + 1, j + 1);
    }

    std::vector<std::uint32_t> id(sites, 0);
    std::size_t n = 0;
    for (std::size_t q = 0; q < sites; ++q)
      if (mass[q] > 0) id[q] = static_cast<std::uint32_t>(n++);
    auto& P = m.particles;
    P.has_rotations = true;
    P.resize(n);
    const double lever = std::max(lt, max_size());
    for (long z = j0; z <= j1; ++z)
      for (long k = k0; k <= k1; ++k) {
        const std::size_t q = site(k, z);
        if (!(mass[q] > 0)) continue;
        const std::uint32_t p = id[q];
        to_specimen(X(k), z * lt + (up(k, z) ? s : 0.0), P.x[p], P.y[p]);
        P.mass[p] = mass[q];
        P.inertia[p] = mass[q] * lever * lever / 48.0;  // a rod of half the cell size
      }
    m.families = {"radial", "tangential"};
    std::vector<double> widest(n, 0.0);
    for (long z = j0; z <= j1; ++z)
      for (long k = k0; k <= k1; ++k) {
        const std::size_t q = site(k, z);
        if (radial[q] > 0) add_wall(m, id[q], id[site(k + 1, z)], 0, radial[q], widest);
        if (tangential[q] > 0) add_wall(m, id[q], id[site(k, z + 1)], 1, tangential[q], widest);
      }
    for (std::size_t p = 0; p < n; ++p) P.radius[p] = 0.5 * widest[p];

    m.section_x = height_;
    m.section_y = width_;
    m.group_names = {"left", "right", "bottom", "top"};
    const auto [xmin, xmax] = std::minmax_element(P.x.begin(), P.x.end());
    const auto [ymin, ymax] = std::minmax_element(P.y.begin(), P.y.end());
    const double x_lo = *xmin, x_hi = *xmax, y_lo = *ymin, y_hi = *ymax;
    for (std::size_t p = 0; p < n; ++p) {
      std::uint32_t g = 0;
      if (P.x[p] <= x_lo + grip_) g |= 1u;
      if (P.x[p] >= x_hi - grip_) g |= 2u;
      if (P.y[p] <= y_lo + grip_) g |= 4u;
      if (P.y[p] >= y_hi - grip_) g |= 8u;
      P.group[p] = g;
    }
  }

  // Cells of l_T by the mean radial size W / N (2 nodes and 3 walls each),
  // over the specimen rotated by the radial angle (its bounding box).
  Size estimate() const override {
    const double c = std::fabs(std::cos(alpha_)), s = std::fabs(std::sin(alpha_));
    const double bw = width_ * c + height_ * s, bh = width_ * s + height_ * c;
    const double cell = l_T_ * ring_.width / (0.5 * static_cast<double>(ring_.halves()));
    const double cells = bw * bh / cell + bw / l_T_ + bh / l_T_;
    return {2.0 * cells, 3.0 * cells, 0};
  }

 private:
  static void add_wall(fracdem::GeneratedModel& m, std::uint32_t a, std::uint32_t b, std::uint16_t family, double w,
                       std::vector<double>& widest) {
    fracdem::GeneratedBond bond{a, b, family};
    bond.width = w;
    m.bonds.push_back(bond);
    widest[a] = std::max(widest[a], w);
    widest[b] = std::max(widest[b], w);
  }
  double max_size() const { return *std::max_element(table_.size.begin(), table_.size.end()); }

  struct CellType {
    double x, area, fraction, wall;  // ring position, A, ρ*/ρ_c, double-wall width t
  };
  double width_, height_, alpha_, l_T_, stagger_;
  double offset_, rho_c_, notch_depth_, notch_width_, grip_;
  wood::SizeTable table_;
  wood::RingLayout ring_;
  std::vector<CellType> types_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "wood", "1.0.0", Wood,
               "spruce cells across year rings: hexagons of Timoshenko walls, density of Wittel et al. Eq. 13, "
               "docs/models/wood.md")
