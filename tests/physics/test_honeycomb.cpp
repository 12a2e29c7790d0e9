// Honeycomb of Timoshenko-beam walls (docs/models/wood.md; Gibson & Ashby, Cellular
// Solids, ch. 4): the generator's geometry (counts, wall lengths, three walls per
// inner node, solid fraction (2/√3) t/l) and the in-plane elasticity of the
// regular honeycomb under uniaxial stress along x (X1): E*/E_s = (4/√3)(t/l)³
// and ν = 1, each within 5 % at t/l = 0.05.

#include <cmath>
#include <cstdio>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::slope;
using fracdem::test::num;

namespace {


// Honeycomb of beams with one law per family; stop and integrator are placeholders.
std::string honeycomb(int nx, int ny, double l, double t, double angle = 30, double height_ratio = 1,
                      const std::string& extra = "") {
  const std::string beam = "type: timoshenko_beam, E: 1, width: " + num(t);
  return "fracdem: 1\nseed: 1\n"
         "model: {type: honeycomb_lattice, nx: " + std::to_string(nx) + ", ny: " + std::to_string(ny) +
         ", wall_length: " + num(l) + ", angle: " + num(angle) + ", height_ratio: " + num(height_ratio) +
         ", density: 1, wall_width: " + num(t) + "}\n"
         "bonds:\n  - {" + beam + ", family: vertical}\n  - {" + beam + ", family: inclined}\n" + extra +
         (extra.find("integrator:") == std::string::npos ? "integrator: {type: velocity_verlet, dt: 0.01}\n" : "") +
         (extra.find("stop:") == std::string::npos ? "stop: {max_steps: 1}\n" : "");
}


}  // namespace

TEST(Honeycomb, GeneratedCellsHaveTheRightTopologyLengthsAndSolidFraction) {
  const double l = 1.0, t = 0.05;
  // Counts for nx × ny cells: zigzag rows 0..ny of 2nx + 2 nodes, one short at each end row;
  // vertical walls nx + 1 per row of cells; inclined walls 2nx in the end zigzags, 2nx + 1 inside.
  for (auto [nx, ny] : {std::pair{1, 1}, std::pair{7, 5}, std::pair{4, 6}}) {
    auto b = build(honeycomb(nx, ny, l, t));
    const auto& W = b.world();
    const auto& P = W.particles;
    ASSERT_EQ(W.bonds.size(), 2u);
    const std::size_t nodes = (ny + 1) * (2 * nx + 2) - 2;
    const std::size_t vertical = ny * (nx + 1), inclined = 4 * nx + (ny - 1) * (2 * nx + 1);
    EXPECT_EQ(P.n, nodes) << nx << "x" << ny;
    EXPECT_EQ(W.bonds[0].size(), vertical) << nx << "x" << ny;
    EXPECT_EQ(W.bonds[1].size(), inclined) << nx << "x" << ny;
    // Euler: V − E + F = 1 for a simply connected patch of F = nx ny cells.
    EXPECT_EQ(static_cast<long>(nodes) - static_cast<long>(vertical + inclined) + nx * ny, 1);
  }

  // A large regular patch; and a general cell (θ = 20°, h = 1.5 l) for the lengths and directions.
  for (auto [angle, hr] : {std::pair{30.0, 1.0}, std::pair{20.0, 1.5}}) {
    const int nx = 50, ny = 50;
    auto b = build(honeycomb(nx, ny, l, t, angle, hr));
    const auto& W = b.world();
    const auto& P = W.particles;
    const double th = angle * M_PI / 180, h = hr * l;
    std::vector<int> degree(P.n, 0);
    std::vector<double> sx(P.n, 0), sy(P.n, 0);  // sum of unit vectors along the walls of a node
    double total = 0;
    std::size_t nbonds = 0;
    for (std::size_t f = 0; f < 2; ++f) {
      const auto& T = W.bonds[f];
      for (std::size_t k = 0; k < T.size(); ++k) {
        const auto i = T.i[k], j = T.j[k];
        const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], len = std::hypot(dx, dy);
        ASSERT_NEAR(T.rest_length[k], f == 0 ? h : l, 1e-12) << "family " << f << " bond " << k;
        if (f == 0) {  // vertical walls lie along y
          ASSERT_NEAR(dx, 0.0, 1e-12);
        } else {  // inclined walls at ±θ to x
          ASSERT_NEAR(std::fabs(dx), l * std::cos(th), 1e-12);
          ASSERT_NEAR(std::fabs(dy), l * std::sin(th), 1e-12);
        }
        ++degree[i], ++degree[j];
        sx[i] += dx / len, sy[i] += dy / len, sx[j] -= dx / len, sy[j] -= dy / len;
        total += len;
        ++nbonds;
      }
    }
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, mass = 0;
    for (std::size_t p = 0; p < P.n; ++p) {
      x0 = std::min(x0, P.x[p]), x1 = std::max(x1, P.x[p]), y0 = std::min(y0, P.y[p]), y1 = std::max(y1, P.y[p]);
      mass += P.mass[p];
    }
    std::size_t inner = 0, two = 0;
    for (std::size_t p = 0; p < P.n; ++p) {
      ASSERT_TRUE(degree[p] == 2 || degree[p] == 3) << "node " << p << " has " << degree[p] << " walls";
      two += degree[p] == 2;
      const bool interior = P.x[p] > x0 + 1.5 * l && P.x[p] < x1 - 1.5 * l && P.y[p] > y0 + 1.5 * (h + l) &&
                            P.y[p] < y1 - 1.5 * (h + l);
      if (!interior) continue;
      ++inner;
      EXPECT_EQ(degree[p], 3) << "inner node " << p;
      // Half of each wall: density t (h + 2 l)/2 for the three walls of an inner node.
      EXPECT_NEAR(P.mass[p], t * (h + 2 * l) / 2, 1e-14) << "inner node " << p;
      EXPECT_NEAR(P.inertia[p], P.mass[p] * l * l / 12, 1e-15);
      if (angle == 30.0) {  // regular honeycomb: the walls of a node meet at 120°
        EXPECT_NEAR(sx[p], 0.0, 1e-12);
        EXPECT_NEAR(sy[p], 0.0, 1e-12);
      }
    }
    EXPECT_EQ(3 * P.n - 2 * nbonds, two);  // the degrees add up to twice the walls
    EXPECT_GT(inner, P.n / 2);
    EXPECT_NEAR(mass, t * total, 1e-9 * mass);  // the node masses hold all the wall material
    if (angle == 30.0) {
      const double fraction = t * total / ((x1 - x0) * (y1 - y0));
      std::printf("%dx%d regular cells: %zu nodes, %zu walls, solid fraction t·Σl/area = %.5f, (2/√3) t/l = %.5f\n",
                  nx, ny, P.n, nbonds, fraction, 2 / std::sqrt(3.0) * t / l);
      EXPECT_NEAR(fraction, 2 / std::sqrt(3.0) * t / l, 0.02 * 2 / std::sqrt(3.0) * t / l);
    }
    // The sections are the strips the zigzag rows and the rows of cells stand for.
    EXPECT_NEAR(W.section_x, (ny + 1) * (h + l * std::sin(th)), 1e-9);
    EXPECT_NEAR(W.section_y, 2 * nx * l * std::cos(th), 1e-9);
  }
}

namespace {

struct Uniaxial {
  double modulus, poisson, strain, residual;
  long steps;
};

// The regular honeycomb (l = 1, E_s = 1, width t, G = E/2, ny even) stretched by eps
// along `axis` and relaxed by damped dynamics to rest.
// Along x: the end node of every zigzag row is moved along x only: column 0 on the
// left (rows 0..ny-1) and column 2nx+1 on the right (rows 1..ny), plus the two corner
// ends, (1, ny) at the left and (2nx, 0) at the right. Gripping one node per row leaves
// the ends free to contract (two columns would hold the Poisson contraction of ν = 1
// and perturb the whole patch); leaving the corner rows' ends free makes their load
// come in through the vertical walls, a shear lag over many cells.
// Along y: the bottom and top apexes of the cells, y only.
// Strains: slopes of u against the reference position over the interior half along
// the axis, on the "down" nodes (y0 a multiple of the pitch) only: the two sublattices
// shift against each other (the vertical walls keep their length), which would
// otherwise mix into the fit. Stress: the reaction on the upper grips over the section.
Uniaxial uniaxial(int nx, int ny, double t, char axis, double eps) {
  const double l = 1.0, c = l * std::sqrt(3.0) / 2, pitch = 1.5 * l;
  const double Lx = (2 * nx + 1) * c, Ly = ny * pitch + 0.5 * l;  // extent of the nodes
  const bool along_x = axis == 'x';
  const double L = along_x ? Lx : Ly;
  const std::string dofs = along_x ? "x" : "y";
  const double Estar = 4 / std::sqrt(3.0) * t * t * t, rho = 2 / std::sqrt(3.0) * t;
  // Time step from the stiffest mode: a wall's axial vibration against its lightest end
  // node (two walls, mass t l); damping critical for the first axial mode of the patch,
  // ω1 = π c*/L with c*² = E*/ρ*, ρ* = ρ_s (2/√3) t/l. The ramp lasts one period of it.
  const double w_max = 2 * std::sqrt(1.0 * t / l / (t * l)), dt = 0.5 / w_max;
  const double w1 = M_PI * std::sqrt(Estar / rho) / L, ramp = 2 * M_PI / w1;
  // Relaxed when the out-of-balance load is 1e-5 of the force a wall carries.
  const double tol = 1e-5 * Estar * eps * l;
  auto grip = [&](const std::string& group, bool moved) {
    const std::string d = num(moved ? eps * L : 0.0), u = along_x ? "[" + d + ", 0]" : "[0, " + d + "]";
    return "  - {type: displacement, group: " + group + ", u: " + u + ", ramp_time: " + num(moved ? ramp : 1.0) +
           ", dofs: " + dofs + "}\n";
  };
  std::string loading = "loading:\n";
  if (along_x) {
    loading += grip("{x_below: " + num(0.5 * c) + "}", false) +
               grip("{x_below: " + num(1.5 * c) + ", y_above: " + num(ny * pitch - 0.25 * l) + "}", false) +
               grip("{x_above: " + num(Lx - 0.5 * c) + "}", true) +
               grip("{x_above: " + num(Lx - 1.5 * c) + ", y_below: " + num(0.5 * pitch) + "}", true);
  } else {
    loading += grip("{y_below: " + num(0.25 * l) + "}", false) + grip("{y_above: " + num(Ly - 0.25 * l) + "}", true);
  }
  const std::string extra = loading + "damping: {type: viscous, gamma: " + num(2 * w1) + "}\n" +
                            "integrator: {type: velocity_verlet, dt: " + num(dt) + "}\n" +
                            "stop: {max_steps: 1, residual_force: " + num(tol) + "}\n";
  auto b = build(honeycomb(nx, ny, l, t, 30, 1, extra));
  auto& sim = *b.sim;
  const auto& W = b.world();
  const auto& P = W.particles;
  sim.prepare();
  long steps = 0;
  const long min_steps = static_cast<long>(ramp / dt) + 1;
  for (; steps < 1000000; ++steps) {
    sim.step();
    if (steps > min_steps && sim.residual_force() <= tol) break;
  }
  std::vector<double> xs, ux, ys, uy;
  double reaction = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    const double a = (along_x ? P.x0[p] : P.y0[p]) / L;
    const bool held = (along_x ? P.inv_mass_x[p] : P.inv_mass_y[p]) == 0;
    if (held && a > 0.5) reaction -= along_x ? P.fx[p] : P.fy[p];  // the material pulls the grip back
    if (a < 0.25 || a > 0.75) continue;
    if (std::fabs(P.y0[p] / pitch - std::round(P.y0[p] / pitch)) > 1e-9) continue;
    xs.push_back(P.x0[p]);
    ux.push_back(P.x[p] - P.x0[p]);
    ys.push_back(P.y0[p]);
    uy.push_back(P.y[p] - P.y0[p]);
  }
  const double exx = slope(xs, ux), eyy = slope(ys, uy);
  const double along = along_x ? exx : eyy, across = along_x ? eyy : exx;
  const double stress = reaction / (along_x ? W.section_x : W.section_y);
  return {stress / along, -across / along, along, sim.residual_force() / (Estar * eps * l), steps};
}

}  // namespace

TEST(Honeycomb, RegularHoneycombHasGibsonAshbyModulusAndPoissonRatioOne) {
  // Gibson–Ashby count bending only: E*/E_s = (4/√3)(t/l)³, ν = 1, alike along x and y
  // (the regular honeycomb is isotropic in the plane).
  const double t = 0.05, eps = 1e-4, ga = 4 / std::sqrt(3.0) * t * t * t;
  // The same cell with the walls' axial and shear flexibility too (a periodic unit
  // under σ_xx: walls guided at both ends, vertical walls unloaded; per unit force P
  // along x on an inclined wall at θ = 30°, l = 1): axial δa = cos θ/t, transverse
  // δt = sin θ (1 + Φ)/t³ with Φ = (E/G)(t/l)² = 2 t². Along y the regular cell gives
  // the same numbers. About 1.2 % softer than bending alone, ν = 0.990.
  const double th = M_PI / 6, da = std::cos(th) / t, dtr = std::sin(th) * (1 + 2 * t * t) / (t * t * t);
  const double ex = (da * std::cos(th) + dtr * std::sin(th)) / std::cos(th);
  const double ey = (da * std::sin(th) - dtr * std::cos(th)) / (1 + std::sin(th));
  const double E_cell = 1 / (1 + std::sin(th)) / ex, nu_cell = -ey / ex;
  // 20 × 20 cells: the end zones are within the tolerance (30 × 30 moves E* by 0.05 %).
  const int nx = 20, ny = 20;
  for (char axis : {'x', 'y'}) {
    const auto r = uniaxial(nx, ny, t, axis, eps);
    std::printf("%dx%d cells, along %c: relaxed in %ld steps (residual %.1e of a wall's force): "
                "E*/E_s = %.5g = %.4f x Gibson-Ashby (%.4f with axial and shear); nu = %.4f (%.4f); strain %.4g\n",
                nx, ny, axis, r.steps, r.residual, r.modulus, r.modulus / ga, E_cell / ga, r.poisson, nu_cell,
                r.strain);
    RecordProperty(std::string("modulus_over_gibson_ashby_") + axis, std::to_string(r.modulus / ga));
    RecordProperty(std::string("poisson_ratio_") + axis, std::to_string(r.poisson));
    ASSERT_LE(r.residual, 1e-5) << "not relaxed along " << axis;
    EXPECT_NEAR(r.modulus / ga, 1.0, 0.05) << "along " << axis;
    EXPECT_NEAR(r.poisson, 1.0, 0.05) << "along " << axis;
    // Tighter, against the same cell with axial and shear flexibility: 1 %.
    EXPECT_NEAR(r.modulus / E_cell, 1.0, 0.01) << "along " << axis;
    EXPECT_NEAR(r.poisson / nu_cell, 1.0, 0.01) << "along " << axis;
    EXPECT_NEAR(r.strain, eps, 0.05 * eps) << "along " << axis;  // the grips strain the interior as applied
  }
}
