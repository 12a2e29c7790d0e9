// Corotational Timoshenko beam, Wittel et al. Eqs. 2–3 / docs/physics.md "Timoshenko beam":
// rigid motions, the 6×6 frame stiffness matrix, moment balance and Newton's third
// law, and the cantilever under a tip load against P L³/(3EI) + P L/(GA) and
// P L²/(2EI).

#include <cmath>
#include <random>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

namespace {


// A square lattice of beams; stop and integrator are placeholders for direct calls.
std::string beams(int nx, int ny, double E, double h, const std::string& extra = "") {
  return "fracdem: 1\nseed: 3\n"
         "model: {type: square_lattice, nx: " + std::to_string(nx) + ", ny: " + std::to_string(ny) +
         ", spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: timoshenko_beam, E: " + std::to_string(E) + ", width: " + std::to_string(h) + "}]\n"
         "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n" + extra;
}

void rotate_rigidly(fracdem::ParticleState& P, double angle, double cx, double cy) {
  const double c = std::cos(angle), s = std::sin(angle);
  for (std::size_t p = 0; p < P.n; ++p) {
    const double x = P.x[p] - cx, y = P.y[p] - cy;
    P.x[p] = cx + c * x - s * y;
    P.y[p] = cy + s * x + c * y;
    P.theta[p] += angle;
  }
}

double max_load(const fracdem::ParticleState& P) {
  double m = 0;
  for (std::size_t p = 0; p < P.n; ++p) m = std::max({m, std::fabs(P.fx[p]), std::fabs(P.fy[p]), std::fabs(P.torque[p])});
  return m;
}

}  // namespace

TEST(TimoshenkoBeam, RigidMotionsGiveNoForceAndNoMoment) {
  // Up to 90° as issue 3 asks, and far beyond: a fragment may spin many turns (10 rad, −25 rad).
  for (double deg : {0.0, 10.0, 45.0, 90.0, 180.0, 572.96, -1432.4}) {
    auto b = build(beams(5, 4, 3.0, 0.2));
    auto& P = b.world().particles;
    ASSERT_TRUE(P.has_rotations);
    for (std::size_t p = 0; p < P.n; ++p) P.x[p] += 0.37, P.y[p] -= 1.3;  // translation
    rotate_rigidly(P, deg * M_PI / 180.0, 1.1, -0.4);
    b.sim->compute_forces();
    // Rounding in l - l0 and in the angles is ~1e-16 (O(1) coordinates); loads are E times that.
    EXPECT_LT(max_load(P), 1e-12) << deg << " degrees";
    EXPECT_LT(b.sim->potential_energy(), 1e-24) << deg << " degrees";
  }
}

namespace {

// The standard 2D Timoshenko frame element (local axes, dofs u_i v_i θ_i u_j v_j θ_j).
std::array<std::array<double, 6>, 6> frame_stiffness(double E, double G, double A, double I, double L) {
  const double phi = 12 * E * I / (G * A * L * L), k = E * I / (L * L * L * (1 + phi)), a = E * A / L;
  std::array<std::array<double, 6>, 6> K{};
  K[0][0] = K[3][3] = a;
  K[0][3] = K[3][0] = -a;
  const int v[4] = {1, 2, 4, 5};
  const double B[4][4] = {{12, 6 * L, -12, 6 * L},
                          {6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L},
                          {-12, -6 * L, 12, -6 * L},
                          {6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) K[v[r]][v[c]] = k * B[r][c];
  return K;
}

}  // namespace

TEST(TimoshenkoBeam, SmallDisplacementsGiveTheFrameStiffnessMatrix) {
  // One beam of length 1 from (0,0) to (1,0), E = 2, G = E/2 (b = 2a), width 0.3; with the full
  // section as shear area (κ = 1, the default) and with κ = 5/6: Φ = 12 EI/(κGA L²).
  const double E = 2.0, h = 0.3, A = h, I = h * h * h / 12, L = 1.0;
  for (double kappa : {1.0, 5.0 / 6.0})
  for (double orient : {0.0, 0.7}) {
    const double G = 1.0 * kappa;  // the frame matrix sees G only through the shear area
    std::string scene = beams(2, 1, E, h);
    if (kappa != 1.0) scene.replace(scene.find(", width: "), 9, ", shear_factor: " + num(kappa) + ", width: ");
    auto b = build(scene);
    auto& P = b.world().particles;
    // Turn the element (and its reference) by `orient` before the test: build() set the
    // reference along x, so rotate rigidly and compare in the rotated frame.
    rotate_rigidly(P, orient, 0, 0);
    const double c = std::cos(orient), s = std::sin(orient);
    double* q[6] = {&P.x[0], &P.y[0], &P.theta[0], &P.x[1], &P.y[1], &P.theta[1]};
    auto loads = [&](double out[6]) {
      b.sim->compute_forces();
      const double g[6] = {P.fx[0], P.fy[0], P.torque[0], P.fx[1], P.fy[1], P.torque[1]};
      // To local axes: u along the element, v across it.
      out[0] = c * g[0] + s * g[1];
      out[1] = -s * g[0] + c * g[1];
      out[2] = g[2];
      out[3] = c * g[3] + s * g[4];
      out[4] = -s * g[3] + c * g[4];
      out[5] = g[5];
    };
    const auto K = frame_stiffness(E, G, A, I, L);
    const double eps = 1e-6;
    double worst = 0, scale = 0;
    for (int col = 0; col < 6; ++col) {
      // Perturb local dof `col`: translations along the local axes, rotations as they are.
      double dglob[6] = {0, 0, 0, 0, 0, 0};
      if (col == 0 || col == 3) dglob[col] = c * eps, dglob[col + 1] = s * eps;
      else if (col == 1 || col == 4) dglob[col - 1] = -s * eps, dglob[col] = c * eps;
      else dglob[col] = eps;
      double fp[6], fm[6];
      for (int k = 0; k < 6; ++k) *q[k] += dglob[k];
      loads(fp);
      for (int k = 0; k < 6; ++k) *q[k] -= 2 * dglob[k];
      loads(fm);
      for (int k = 0; k < 6; ++k) *q[k] += dglob[k];
      for (int row = 0; row < 6; ++row) {
        const double kfd = -(fp[row] - fm[row]) / (2 * eps);
        worst = std::max(worst, std::fabs(kfd - K[row][col]));
        scale = std::max(scale, std::fabs(K[row][col]));
        EXPECT_NEAR(kfd, K[row][col], 1e-6 * 6.0) << "K[" << row << "][" << col << "] at orientation " << orient;
      }
    }
    // Central differences: truncation ~ eps² K''' ~ 1e-12, rounding ~ 1e-16/eps ~ 1e-10.
    EXPECT_LT(worst, 1e-6 * scale) << "orientation " << orient;
  }
}

TEST(TimoshenkoBeam, MomentBalanceAndNewtonsThirdLaw) {
  auto b = build(beams(6, 5, 5.0, 0.25));
  auto& P = b.world().particles;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] += u(rng), P.y[p] += u(rng), P.theta[p] += 2 * u(rng);
  b.sim->compute_forces();
  const auto& t = b.world().bonds[0];
  double scale = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double dx = P.x[t.j[k]] - P.x[t.i[k]], dy = P.y[t.j[k]] - P.y[t.i[k]];
    const double l = std::sqrt(dx * dx + dy * dy);
    const double mom = std::fabs(t.ti[k]) + std::fabs(t.tj[k]);
    EXPECT_NEAR(t.ti[k] + t.tj[k] + l * t.shear_force[k], 0.0, 1e-13 * (1 + mom)) << "bond " << k;
    scale = std::max(scale, mom);
  }
  ASSERT_GT(scale, 1e-3);  // the perturbation did bend the beams
  double sx = 0, sy = 0, mz = 0;
  for (std::size_t p = 0; p < P.n; ++p) {
    sx += P.fx[p];
    sy += P.fy[p];
    mz += P.torque[p] + P.x[p] * P.fy[p] - P.y[p] * P.fx[p];  // angular momentum balance about 0
  }
  EXPECT_NEAR(sx, 0.0, 1e-12);
  EXPECT_NEAR(sy, 0.0, 1e-12);
  EXPECT_NEAR(mz, 0.0, 1e-11);
}

TEST(TimoshenkoBeam, EnergyGradientIsTheLoad) {
  auto b = build(beams(3, 3, 4.0, 0.3));
  auto& P = b.world().particles;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] += u(rng), P.y[p] += u(rng), P.theta[p] += u(rng);
  b.sim->compute_forces();
  const std::size_t q = 4;  // the middle node has four beams
  const double f[3] = {P.fx[q], P.fy[q], P.torque[q]};
  double* c[3] = {&P.x[q], &P.y[q], &P.theta[q]};
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6;
    *c[k] += h;
    const double ep = b.sim->potential_energy();
    *c[k] -= 2 * h;
    const double em = b.sim->potential_energy();
    *c[k] += h;
    EXPECT_NEAR(f[k], -(ep - em) / (2 * h), 1e-7) << "component " << k;
  }
}

namespace {

struct TipResult {
  double deflection, rotation, residual;
  long steps;
};

// Cantilever along x of n elements, clamped at x = 0 (x, y and θ), tip load -P in y,
// relaxed by damped dynamics until the out-of-balance load is 1e-5 of P. (The floor
// set by rounding is about E A/l0 × ulp(x) ≈ 1e-15 here, 1e-6 of P: tighter is noise.)
TipResult cantilever(int n, double L, double E, double h, double P, const std::string& integrator) {
  const double s = L / n;
  const std::string scene =
      "fracdem: 1\n"
      "model: {type: square_lattice, nx: " + std::to_string(n + 1) + ", ny: 1, spacing: " + num(s) +
      ", density: 1.0}\n"
      "bonds: [{type: timoshenko_beam, E: " + num(E) + ", width: " + num(h) + "}]\n"
      "integrator: {type: " + integrator + ", dt: 1}\n"  // dt replaced below
      "loading:\n"
      "  - {type: velocity, group: {x_below: " + num(0.5 * s) + "}, v: [0, 0], dofs: xyt}\n"
      "  - {type: force, group: {x_above: " + num(L - 0.5 * s) + "}, F: [0, " + num(-P) + "]}\n"
      "damping: {type: viscous, gamma: 1}\n"  // replaced below
      "stop: {max_steps: 1, residual_force: " + num(1e-5 * P) + "}\n";
  // Time step from the stiffest element mode, damping near critical for the first bending mode.
  const double A = h, I = h * h * h / 12, m = s * s;  // node mass: density s²
  const double w_axial = 2 * std::sqrt(E * A / s / m);
  const double w_rot = std::sqrt(2 * 4 * E * I / s / (m * s * s / 6)) * 2;
  // Verlet is stable to ωΔt = 2, Gear5 (c0 = 3/16) to about 0.5 (test_integrators).
  const double dt = (integrator == "gear5" ? 0.2 : 0.5) / std::max(w_axial, w_rot);
  const double w1 = 3.516 * std::sqrt(E * I / ((m / s) * L * L * L * L));
  fracdem::SceneOptions o;
  o.set = {"integrator.dt=" + num(dt), "damping.gamma=" + num(2 * w1)};
  auto b = build(scene, o);
  auto& sim = *b.sim;
  auto& Pt = b.world().particles;
  sim.prepare();
  long steps = 0;
  const long max_steps = 2000000;
  for (; steps < max_steps; ++steps) {
    sim.step();
    if (steps > 100 && sim.residual_force() <= 1e-5 * P) break;
  }
  const std::size_t tip = Pt.n - 1;
  return {Pt.y[tip] - Pt.y0[tip], Pt.theta[tip] - Pt.theta0[tip], sim.residual_force(), steps};
}

}  // namespace

TEST(TimoshenkoBeam, CantileverTipDeflectionAndRotation) {
  // Slender (L/h = 50: shear 0.02 % of the deflection) and deep (L/h = 5: shear 2 %).
  const double L = 1.0, E = 1.0;
  for (const std::string integrator : {"velocity_verlet", "gear5"})
  for (double h : {0.02, 0.2}) {
    const double A = h, I = h * h * h / 12, G = E / 2;
    // Tip deflection about 1e-3 L: geometric nonlinearity is of order (δ/L)² = 1e-6.
    const double P = 1e-3 * 3 * E * I / (L * L * L);
    const auto r = cantilever(20, L, E, h, P, integrator);
    const double bending = P * L * L * L / (3 * E * I), shear = P * L / (G * A);
    const double rot = P * L * L / (2 * E * I);
    std::printf("%s, h/L = %.2f: %ld steps, residual %.2g P; deflection %.6g (Timoshenko %.6g, shear part %.2f %%), "
                "rotation %.6g (%.6g)\n",
                integrator.c_str(), h, r.steps, r.residual / P, -r.deflection, bending + shear, 100 * shear / (bending + shear),
                -r.rotation, rot);
    ASSERT_LE(r.residual, 1e-5 * P) << "not relaxed";
    // Issue 3 asks for 1 %; relaxation to 1e-5 P and (δ/L)² = 1e-6 allow 0.1 %.
    EXPECT_NEAR(-r.deflection, bending + shear, 0.001 * (bending + shear)) << integrator << " h/L = " << h;
    EXPECT_NEAR(-r.rotation, rot, 0.001 * rot) << integrator << " h/L = " << h;
    if (h == 0.2) {  // the shear term matters here: bending alone is off by more than the tolerance
      EXPECT_GT(std::fabs(-r.deflection - bending), 0.01 * bending);
    }
  }
}
