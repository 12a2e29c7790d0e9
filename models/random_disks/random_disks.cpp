// Polydisperse loose disks filling a rectangle (granular packings for contact
// scenes), optionally in a U-shaped container of fixed boundary disks. No bonds.
//
// Sites: an nx × ny grid of square cells of side s (the spacing); the site
// rectangle is [0, nx s] × [0, ny s]. Disk p = j nx + i (row-major) sits in cell
// (i, j), centre (i + ½) s, (j + ½) s. Radii are uniform in [r_min, r_max]
// (r_max ≤ s/2), drawn from the counter-based generator: stream 0 of
// fracdem::uniform01(seed, p, ·) gives the radius, streams 1 and 2 the jitter.
// Jitter: the centre moves by (2u − 1) · jitter · (s/2 − r) along x and along y,
// so the disk stays inside its own cell and no two disks overlap at the start
// (jitter 1 lets neighbours touch at most). The same seed gives the same packing
// on any machine and thread count.
//
// Mass density π r² (unit thickness), moment of inertia ½ m r² (a uniform disk).
//
// Container (walls: true): disks of radius r_w = r_max, neighbours' centres
// d = wall_spacing · 2 r_w apart (default 0.9: they overlap by 0.2 r_w, so no
// disk of any radius passes between them), placed OUTSIDE the site rectangle:
// a bottom row on y = −r_w from x = −r_w rightwards in steps of d up to the first
// position x_R ≥ nx s + r_w, a left column on x = −r_w and a right column on
// x = x_R (so the box is up to d wider than the site rectangle on the right),
// both in steps of d upwards from their corner disk until wall_height (default
// ny s) is reached. Every neighbour distance is exactly d. Overlapping container disks press on
// each other: hertz_disk counts that elastic energy in potential_energy (a
// constant offset) and the clamps carry the force. wall_spacing 1 makes them just
// touch: no force, and still nothing leaks (passing a point contact of two clamped
// disks needs overlaps of the order of the radius). The container disks
// touch the site rectangle from outside, so they overlap no site disk. They are
// ordinary particles (density π r_w², ½ m r_w²) with bit 1 of ParticleState::group
// set (group value 2; site disks have 0). Loadings select by reference position,
// and the container is the only thing outside the rectangle, so a scene fixes it
// with three clamps (velocity v: [0, 0], dofs: xyt):
//   {x_below: 0} (left column and the bottom-left corner),
//   {x_above: nx s} (right column and the bottom-right corner; x_R > nx s),
//   {y_below: 0} (bottom row).
// Site disks have x > 0, x < nx s and y > 0 for any jitter.
//
// Sections: section_x = ny s and section_y = nx s (the site rectangle).

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"
#include "fracdem/random.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint32_t kWallGroup = 1u << 1;  // bit 1: container disk

class RandomDisks final : public fracdem::Generator {
 public:
  explicit RandomDisks(const fracdem::Params& p)
      : nx_(p.integer("nx")), ny_(p.integer("ny")), s_(p.number("spacing")), rmin_(p.number("r_min")),
        rmax_(p.number("r_max")), density_(p.number("density")), jitter_(p.number("jitter")),
        walls_(p.boolean("walls")), wall_height_(p.has("wall_height") ? p.number("wall_height") : ny_ * s_),
        wall_spacing_(p.number("wall_spacing")) {
    char msg[200];
    if (rmin_ > rmax_) {
      std::snprintf(msg, sizeof msg, "%s.r_min: %g is larger than r_max %g", p.where().c_str(), rmin_, rmax_);
      throw std::runtime_error(msg);
    }
    if (rmax_ > 0.5 * s_ * (1 + 1e-12)) {
      std::snprintf(msg, sizeof msg, "%s.r_max: %g exceeds spacing/2 = %g; disks would overlap at the start",
                    p.where().c_str(), rmax_, 0.5 * s_);
      throw std::runtime_error(msg);
    }
  }

  static void describe(fracdem::Schema& s) {
    s.integer("nx").min(1).max(1e8).required().doc("sites per row (one disk per site)");
    s.integer("ny").min(1).max(1e8).required().doc("rows of sites");
    s.number("spacing").unit("m").positive().required().doc("site spacing s: cell side of the site grid");
    s.number("r_min").unit("m").positive().required().doc("smallest radius (radii uniform in [r_min, r_max])");
    s.number("r_max").unit("m").positive().required().doc("largest radius, at most spacing/2 (no initial overlap)");
    s.number("density").unit("kg/m^3").positive().required().doc(
        "mass density: mass = density π r², moment of inertia ½ m r²");
    s.number("jitter").unit("1").min(0).max(1).fallback(0.5).doc(
        "random shift of each centre as a fraction of its free room s/2 − r along x and y (0: on the grid)");
    s.boolean("walls").fallback(false).doc(
        "add a U-shaped container of disks of radius r_max outside the site rectangle (x < 0, x > nx s, y < 0), "
        "group bit 1; clamp it with loadings on {x_below: 0}, {x_above: nx s}, {y_below: 0}");
    s.number("wall_height").unit("m").positive().doc("height the side walls reach (default ny · spacing)");
    s.number("wall_spacing").unit("1").positive().max(1).fallback(0.9).doc(
        "largest centre distance of neighbouring container disks over 2 r_max (< 1: they overlap; 1: they touch)");
  }

  void generate(std::uint64_t seed, fracdem::GeneratedModel& m) override {
    const std::size_t nx = static_cast<std::size_t>(nx_), ny = static_cast<std::size_t>(ny_);
    const double width = nx * s_, height = ny * s_, rw = rmax_;

    // Container centres, bottom row left to right, then the left and the right column upwards.
    std::vector<double> wx, wy;
    if (walls_) {
      const double d = wall_spacing_ * 2 * rw;
      // 1e-9: a span that is a whole number of steps (wall_spacing 1, r_max = s/2) gets no extra disk.
      auto steps = [d](double length) { return static_cast<std::size_t>(std::ceil(length / d * (1 - 1e-9))); };
      const std::size_t nb = steps(width + 2 * rw), nc = steps(wall_height_ + rw);
      for (std::size_t k = 0; k <= nb; ++k) wx.push_back(-rw + k * d), wy.push_back(-rw);
      for (double xc : {-rw, -rw + nb * d})
        for (std::size_t k = 1; k <= nc; ++k) wx.push_back(xc), wy.push_back(-rw + k * d);
    }

    auto& P = m.particles;
    P.has_rotations = true;
    P.resize(nx * ny + wx.size());
    auto put = [&](std::size_t p, double x, double y, double r) {
      P.x[p] = x;
      P.y[p] = y;
      P.radius[p] = r;
      P.mass[p] = density_ * kPi * r * r;
      P.inertia[p] = 0.5 * P.mass[p] * r * r;
    };
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t p = j * nx + i;
        const double r = rmin_ + (rmax_ - rmin_) * fracdem::uniform01(seed, p, 0);
        const double room = std::max(0.5 * s_ - r, 0.0) * jitter_;
        const double ux = 2 * fracdem::uniform01(seed, p, 1) - 1, uy = 2 * fracdem::uniform01(seed, p, 2) - 1;
        put(p, (i + 0.5) * s_ + room * ux, (j + 0.5) * s_ + room * uy, r);
      }
    for (std::size_t k = 0; k < wx.size(); ++k) {
      put(nx * ny + k, wx[k], wy[k], rw);
      P.group[nx * ny + k] = kWallGroup;
    }
    m.families.clear();
    m.bonds.clear();
    m.section_x = height;
    m.section_y = width;
  }

 private:
 public:
  Size estimate() const override {
    const double n = double(nx_) * double(ny_);
    // The container's disks, wall_spacing × 2 r_max apart along its three sides.
    const double wall = walls_ ? (double(nx_) * s_ + 2.0 * wall_height_) / (wall_spacing_ * 2.0 * rmax_) : 0.0;
    return {n + wall, 0, 0};
  }

 private:
  std::int64_t nx_, ny_;
  double s_, rmin_, rmax_, density_, jitter_;
  bool walls_;
  double wall_height_, wall_spacing_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "random_disks", "1.0.0", RandomDisks,
               "polydisperse jittered disks in a rectangle, optional U-shaped container of boundary disks; no bonds")
