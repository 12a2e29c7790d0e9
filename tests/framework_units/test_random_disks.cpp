// Generator random_disks (models/random_disks): radii in [r_min, r_max] from the
// counter-based generator (deterministic per seed), no initial overlap at any
// jitter, disks inside their sites, mass and inertia of a uniform disk, the
// container outside the site rectangle and closed (no gap a disk could pass),
// the selectors the docs give pick exactly the container, no bonds; a scene
// without walls or with wall_spacing 1 starts without contact force; a settling
// box with friction gives bit-identical states on 1 and 2 threads.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "broad_phase.hpp"
#include "harness.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string scene(const std::string& model, const std::string& extra = "") {
  return "fracdem: 1\nseed: 5\nmodel: {type: random_disks, " + model +
         "}\n"
         "contacts: [{type: hertz_disk, E: 1.0e6, nu: 0.3}]\n"
         "integrator: {type: velocity_verlet, dt: 1.0e-4}\n"
         "stop: {max_steps: 1}\n" +
         extra;
}

// Smallest gap r_i + r_j − distance over all pairs of the given index range (brute force).
double min_gap(const fracdem::ParticleState& P, std::size_t lo, std::size_t hi) {
  double g = 1e300;
  for (std::size_t a = lo; a < hi; ++a)
    for (std::size_t b = a + 1; b < hi; ++b)
      g = std::min(g, std::hypot(P.x[b] - P.x[a], P.y[b] - P.y[a]) - P.radius[a] - P.radius[b]);
  return g;
}

TEST(RandomDisks, RadiiMassesAndNoOverlapAtAnyJitter) {
  for (double jitter : {0.0, 0.5, 1.0}) {
    auto b = fracdem::test::build(scene("nx: 30, ny: 20, spacing: 2.0, r_min: 0.2, r_max: 1.0, density: 3.0, jitter: " +
                                        std::to_string(jitter)));
    const auto& P = b.world().particles;
    ASSERT_EQ(P.n, 600u);
    EXPECT_EQ(b.world().bonds.size(), 0u);
    double rlo = 1e300, rhi = 0, rsum = 0;
    for (std::size_t p = 0; p < P.n; ++p) {
      const double r = P.radius[p];
      rlo = std::min(rlo, r), rhi = std::max(rhi, r), rsum += r;
      ASSERT_GE(r, 0.2);
      ASSERT_LE(r, 1.0);
      EXPECT_DOUBLE_EQ(P.mass[p], 3.0 * kPi * r * r);
      EXPECT_EQ(P.group[p], 0u);
      // Inside its own site (i, j) = (p % nx, p / nx), whatever the jitter.
      const double i = static_cast<double>(p % 30), j = static_cast<double>(p / 30);
      EXPECT_GE(P.x[p] - r, 2.0 * i - 1e-12);
      EXPECT_LE(P.x[p] + r, 2.0 * (i + 1) + 1e-12);
      EXPECT_GE(P.y[p] - r, 2.0 * j - 1e-12);
      EXPECT_LE(P.y[p] + r, 2.0 * (j + 1) + 1e-12);
      if (jitter == 0.0) {
        EXPECT_DOUBLE_EQ(P.x[p], 2.0 * i + 1.0);
      }
    }
    EXPECT_LT(rlo, 0.25);  // the range is used, uniform: mean near 0.6
    EXPECT_GT(rhi, 0.95);
    EXPECT_NEAR(rsum / P.n, 0.6, 0.03);
    EXPECT_GE(min_gap(P, 0, P.n), -1e-12) << "jitter " << jitter;
    if (jitter > 0) {
      EXPECT_LT(min_gap(P, 0, P.n), 0.05) << "jitter " << jitter << " should bring some disks close";
    }
  }
}

TEST(RandomDisks, InertiaOfAUniformDiskWithFriction) {
  // Friction asks for rotations: the generator provides ½ m r².
  auto b = fracdem::test::build(
      "fracdem: 1\nseed: 5\nmodel: {type: random_disks, nx: 5, ny: 4, spacing: 1.0, r_min: 0.3, r_max: 0.5, density: 1}\n"
      "contacts: [{type: hertz_disk, E: 1.0e6, nu: 0.3, mu: 0.5, gamma_t: 10}]\n"
      "integrator: {type: velocity_verlet, dt: 1.0e-4}\nstop: {max_steps: 1}\n");
  const auto& P = b.world().particles;
  ASSERT_TRUE(P.has_rotations);
  for (std::size_t p = 0; p < P.n; ++p) EXPECT_DOUBLE_EQ(P.inertia[p], 0.5 * P.mass[p] * P.radius[p] * P.radius[p]);
}

TEST(RandomDisks, SameSeedSamePackingOtherSeedAnother) {
  const std::string m = "nx: 12, ny: 7, spacing: 1.0, r_min: 0.2, r_max: 0.5, density: 1, jitter: 0.7";
  auto a = fracdem::test::build(scene(m));
  auto b = fracdem::test::build(scene(m));
  fracdem::SceneOptions other;
  other.seed = 6;
  auto c = fracdem::test::build(scene(m), other);
  const auto &A = a.world().particles, &B = b.world().particles, &C = c.world().particles;
  EXPECT_EQ(A.x, B.x);
  EXPECT_EQ(A.y, B.y);
  EXPECT_EQ(A.radius, B.radius);
  EXPECT_NE(A.radius, C.radius);
  EXPECT_NE(A.x, C.x);
}

TEST(RandomDisks, ContainerOutsideClosedAndSelectable) {
  for (double ws : {0.9, 1.0}) {
    const double s = 1.0, rmax = 0.45;
    auto b = fracdem::test::build(scene("nx: 20, ny: 10, spacing: 1.0, r_min: 0.1, r_max: 0.45, density: 1, jitter: 1, "
                                        "walls: true, wall_height: 12, wall_spacing: " + std::to_string(ws),
                                        "loading: [{type: velocity, group: {x_below: 0}, v: [0, 0], dofs: xyt},\n"
                                        "          {type: velocity, group: {x_above: 20}, v: [0, 0], dofs: xyt},\n"
                                        "          {type: velocity, group: {y_below: 0}, v: [0, 0], dofs: xyt}]\n"));
    const auto& P = b.world().particles;
    const std::size_t sites = 200;
    ASSERT_GT(P.n, sites);
    const double width = 20 * s;
    std::vector<std::size_t> bottom, left, right;
    for (std::size_t p = sites; p < P.n; ++p) {
      EXPECT_EQ(P.group[p], 2u) << "container disks have bit 1 of group set";
      EXPECT_DOUBLE_EQ(P.radius[p], rmax);
      EXPECT_TRUE(P.x[p] < 0 || P.x[p] > width || P.y[p] < 0) << "container disk " << p << " inside the rectangle";
      if (P.y[p] == -rmax) bottom.push_back(p);
      if (P.x[p] == -rmax && P.y[p] > -rmax) left.push_back(p);
      if (P.x[p] > width + rmax - 1e-12 && P.y[p] > -rmax) right.push_back(p);
    }
    // The rows: the bottom from corner to corner, both columns to wall_height.
    auto spacing_ok = [&](const std::vector<std::size_t>& v, const char* what) {
      ASSERT_GE(v.size(), 2u) << what;
      for (std::size_t k = 1; k < v.size(); ++k) {
        const double d = std::hypot(P.x[v[k]] - P.x[v[k - 1]], P.y[v[k]] - P.y[v[k - 1]]);
        EXPECT_LE(d, 2 * rmax * ws * (1 + 1e-12)) << what << " " << k;
        EXPECT_GT(d, 2 * rmax * ws * 0.9) << what << " " << k;
      }
    };
    spacing_ok(bottom, "bottom");
    spacing_ok(left, "left");
    spacing_ok(right, "right");
    EXPECT_NEAR(P.x[bottom.front()], -rmax, 1e-12);
    EXPECT_GE(P.x[bottom.back()], width + rmax - 1e-12);  // the right column stands on the last one
    EXPECT_LT(P.x[bottom.back()], width + rmax + 2 * rmax * ws);
    EXPECT_DOUBLE_EQ(P.x[right.front()], P.x[bottom.back()]);
    EXPECT_NEAR(P.y[right.front()] - P.y[bottom.back()], 2 * rmax * ws, 1e-12);
    EXPECT_NEAR(P.y[left.front()] - P.y[bottom.front()], 2 * rmax * ws, 1e-12);
    EXPECT_GE(P.y[left.back()], 12.0);
    EXPECT_GE(P.y[right.back()], 12.0);
    EXPECT_EQ(left.size() + right.size() + bottom.size(), P.n - sites) << "bottom row, left and right column";
    // No site disk overlaps the container; container disks touch or overlap their neighbours only.
    for (std::size_t p = 0; p < sites; ++p)
      for (std::size_t q = sites; q < P.n; ++q)
        ASSERT_GE(std::hypot(P.x[q] - P.x[p], P.y[q] - P.y[p]), P.radius[p] + P.radius[q] - 1e-12);
    // The three clamps select the container and nothing else.
    std::vector<int> clamped(P.n, 0);
    for (std::size_t p = 0; p < P.n; ++p) clamped[p] = P.inv_mass_x[p] == 0.0 && P.inv_mass_y[p] == 0.0;
    for (std::size_t p = 0; p < P.n; ++p) EXPECT_EQ(clamped[p], p >= sites ? 1 : 0) << p;
    // Contact energy at the start: zero when the container disks just touch.
    b.sim->update_neighbors(true);
    if (ws == 1.0) {
      EXPECT_LT(b.sim->potential_energy(), 1e-9);
    } else {
      EXPECT_GT(b.sim->potential_energy(), 0.0);
    }
  }
}

TEST(RandomDisks, SettlingIsBitIdenticalOnOneAndTwoThreads) {
  // 80 × 60 disks: above fracdem::kParallelGrain particles and pairs, so the loops do split.
  const std::string text =
      "fracdem: 1\nseed: 3\n"
      "model: {type: random_disks, nx: 80, ny: 60, spacing: 0.01, r_min: 0.0035, r_max: 0.005, density: 2500,"
      " jitter: 0.8, walls: true}\n"
      "contacts: [{type: hertz_disk, E: 1.0e9, nu: 0.3, gamma_n: 3000, mu: 0.5, gamma_t: 3000}]\n"
      "gravity: {g: [0, -100]}\n"
      "neighbors: {skin: 2.0e-3}\n"
      "integrator: {type: velocity_verlet, dt: 2.0e-5}\n"
      "loading: [{type: velocity, group: {x_below: 0}, v: [0, 0], dofs: xyt},\n"
      "          {type: velocity, group: {x_above: 0.8}, v: [0, 0], dofs: xyt},\n"
      "          {type: velocity, group: {y_below: 0}, v: [0, 0], dofs: xyt}]\n"
      "stop: {max_steps: 1}\n";
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto b = fracdem::test::build(text);
    for (int k = 0; k < 1500; ++k) b.sim->step();
    omp_set_num_threads(1);
    return b;
  };
  auto one = run(1), two = run(2);
  const auto &A = one.world().particles, &B = two.world().particles;
  ASSERT_GT(one.world().contacts.size(), 4096u);
  std::size_t touching = 0;
  for (double o : one.world().contacts.overlap) touching += o > 0;
  EXPECT_GT(touching, 1000u) << "the bottom rows must have landed";
  EXPECT_EQ(A.x, B.x);
  EXPECT_EQ(A.y, B.y);
  EXPECT_EQ(A.vx, B.vx);
  EXPECT_EQ(A.omega, B.omega);
  EXPECT_EQ(one.world().contacts.i, two.world().contacts.i);
  EXPECT_EQ(one.world().contacts.fxi, two.world().contacts.fxi);
}

TEST(RandomDisks, RefusesOverlappingRadii) {
  EXPECT_THROW(fracdem::test::build(scene("nx: 3, ny: 3, spacing: 1.0, r_min: 0.2, r_max: 0.51, density: 1")),
               std::exception);
  EXPECT_THROW(fracdem::test::build(scene("nx: 3, ny: 3, spacing: 1.0, r_min: 0.4, r_max: 0.3, density: 1")),
               std::exception);
}

}  // namespace
