// fracdem::BroadPhase (framework/src/broad_phase.cpp) against an O(N²) brute force:
// exact pair sets after a build on uniform, clustered, polydisperse (radius ratio
// 10), far-outlier and degenerate sets; the Verlet-skin guarantee (every touching
// pair is a candidate) after every step of random motion, with a forced rebuild
// equal to brute force; bonded-pair exclusion and the pair's return once the bond
// breaks; the gather lists of the contact table; contact history carried by pair.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "broad_phase.hpp"
#include "fracdem/random.hpp"

namespace {

using fracdem::BroadPhase;
using fracdem::ContactTable;
using fracdem::World;
using Pair = std::pair<std::uint32_t, std::uint32_t>;

constexpr double kPi = 3.14159265358979323846;

// Portable deterministic numbers: the kernel's counter-based generator.
struct Rng {
  std::uint64_t seed, next = 0;
  double u() { return fracdem::uniform01(seed, next++, 0); }
  double u(double a, double b) { return a + (b - a) * u(); }
  double normal() { return std::sqrt(-2 * std::log(u())) * std::cos(2 * kPi * u()); }
};

World make_world(std::size_t n) {
  World w;
  w.particles.resize(n);
  return w;
}

void set_particle(World& w, std::size_t p, double x, double y, double r) {
  w.particles.x[p] = x;
  w.particles.y[p] = y;
  w.particles.radius[p] = r;
  w.particles.mass[p] = 1.0;
}

// Uniform positions in a square sized for a solid fraction of about `phi`.
World uniform_set(std::size_t n, double rmin, double rmax, double phi, std::uint64_t seed) {
  Rng g{seed};
  World w = make_world(n);
  const double rm = 0.5 * (rmin + rmax);
  const double side = std::sqrt(n * kPi * rm * rm / phi);
  for (std::size_t p = 0; p < n; ++p) set_particle(w, p, g.u(0, side), g.u(0, side), g.u(rmin, rmax));
  return w;
}

// A few Gaussian clusters of very different density.
World clustered_set(std::size_t n, std::uint64_t seed) {
  Rng g{seed};
  World w = make_world(n);
  const double cx[] = {0, 40, -25, 10}, cy[] = {0, 5, 30, -35}, sig[] = {2.0, 6.0, 1.0, 10.0};
  for (std::size_t p = 0; p < n; ++p) {
    const int c = static_cast<int>(p % 4);
    set_particle(w, p, cx[c] + sig[c] * g.normal(), cy[c] + sig[c] * g.normal(), g.u(0.3, 0.6));
  }
  return w;
}

// Radius ratio 10: mostly small disks, one in ten a large one, log-uniform between.
World polydisperse_set(std::size_t n, std::uint64_t seed) {
  Rng g{seed};
  World w = make_world(n);
  const double side = 60 * std::sqrt(n / 3000.0);  // solid fraction about 0.3
  for (std::size_t p = 0; p < n; ++p) {
    const double v = g.u();
    const double r = v < 0.1 ? 1.0 : v < 0.8 ? 0.1 : 0.1 * std::pow(10.0, g.u());
    set_particle(w, p, g.u(0, side), g.u(0, side), r);
  }
  return w;
}

// A dense uniform set plus far outliers (1e6 away), two of which touch each other:
// the grid's cell cap must keep every pair.
World outlier_set(std::size_t n, std::uint64_t seed) {
  World w = uniform_set(n, 0.4, 0.6, 0.6, seed);
  auto& P = w.particles;
  const std::size_t m = n + 4;
  for (auto* c : {&P.x, &P.y, &P.x0, &P.y0, &P.vx, &P.vy, &P.fx, &P.fy, &P.mass, &P.inv_mass_x, &P.inv_mass_y,
                  &P.radius})
    c->resize(m, 0.0);
  P.group.resize(m, 0);
  P.n = m;
  set_particle(w, n + 0, 1e6, 0.0, 0.5);
  set_particle(w, n + 1, 1e6 + 0.9, 0.3, 0.5);  // touches n + 0
  set_particle(w, n + 2, -1e6, 1e6, 0.5);
  set_particle(w, n + 3, 0.0, -1e6, 2.0);
  return w;
}

// Pairs i < j with distance < r_i + r_j + skin, sorted by (i, j), intact bonds excluded.
std::vector<Pair> brute_force(const World& w, double skin) {
  std::set<Pair> bonded;
  for (auto& t : w.bonds)
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) bonded.insert({std::min(t.i[b], t.j[b]), std::max(t.i[b], t.j[b])});
  const auto& P = w.particles;
  std::vector<Pair> out;
  for (std::uint32_t a = 0; a < P.n; ++a)
    for (std::uint32_t b = a + 1; b < P.n; ++b) {
      const double dx = P.x[b] - P.x[a], dy = P.y[b] - P.y[a];
      const double reach = P.radius[a] + P.radius[b] + skin;
      if (dx * dx + dy * dy < reach * reach && !bonded.count({a, b})) out.push_back({a, b});
    }
  return out;
}

std::vector<Pair> pairs_of(const ContactTable& t) {
  std::vector<Pair> out;
  for (std::size_t c = 0; c < t.size(); ++c) out.push_back({t.i[c], t.j[c]});
  return out;
}

// The table's columns and gather lists are consistent with its pairs.
void expect_consistent(const ContactTable& t, std::size_t n, bool rotations, const std::string& what) {
  const std::size_t m = t.size();
  ASSERT_EQ(t.j.size(), m) << what;
  for (std::size_t c = 0; c < m; ++c) {
    ASSERT_LT(t.i[c], t.j[c]) << what << " pair " << c;
    ASSERT_LT(t.j[c], n) << what << " pair " << c;
    if (c) {
      ASSERT_TRUE(Pair(t.i[c - 1], t.j[c - 1]) < Pair(t.i[c], t.j[c])) << what << ": not sorted at " << c;
    }
  }
  for (auto* col : {&t.overlap, &t.normal_force, &t.fxi, &t.fyi}) ASSERT_EQ(col->size(), m) << what;
  if (rotations) {
    ASSERT_EQ(t.ti.size(), m) << what;
    ASSERT_EQ(t.tj.size(), m) << what;
  }
  ASSERT_EQ(t.adj_offset.size(), n + 1) << what;
  ASSERT_EQ(t.adj_offset[0], 0u) << what;
  ASSERT_EQ(t.adj_offset[n], 2 * m) << what;
  ASSERT_EQ(t.adj.size(), 2 * m) << what;
  std::vector<int> seen(2 * m, 0);
  for (std::size_t p = 0; p < n; ++p) {
    ASSERT_LE(t.adj_offset[p], t.adj_offset[p + 1]) << what;
    for (std::uint32_t k = t.adj_offset[p]; k < t.adj_offset[p + 1]; ++k) {
      const std::uint32_t e = t.adj[k], c = e >> 1;
      ASSERT_LT(c, m) << what;
      ASSERT_EQ((e & 1u) ? t.j[c] : t.i[c], p) << what << ": list of particle " << p << " names pair " << c;
      if (k > t.adj_offset[p]) {
        ASSERT_LT(t.adj[k - 1] >> 1, c) << what << ": list of " << p << " not in pair order";
      }
      ++seen[e];
    }
  }
  for (std::size_t e = 0; e < 2 * m; ++e) ASSERT_EQ(seen[e], 1) << what << ": pair end " << e;
}

void expect_matches_brute_force(const World& w, double skin, const std::string& what) {
  BroadPhase bp(skin);
  ContactTable t;
  bp.build(w, t, true);
  expect_consistent(t, w.particles.n, true, what);
  const auto want = brute_force(w, skin), got = pairs_of(t);
  EXPECT_EQ(got.size(), want.size()) << what;
  EXPECT_TRUE(got == want) << what << ": pair sets differ";
  // update() on a fresh broad phase builds too, and again with force.
  BroadPhase bp2(skin);
  ContactTable t2;
  EXPECT_TRUE(bp2.update(w, t2, false));
  EXPECT_TRUE(pairs_of(t2) == want) << what;
  EXPECT_FALSE(bp2.update(w, t2, false)) << what << ": nothing moved, no rebuild";
  EXPECT_TRUE(bp2.update(w, t2, false, true)) << what;
  EXPECT_TRUE(pairs_of(t2) == want) << what;
  expect_consistent(t2, w.particles.n, false, what);
}

TEST(BroadPhase, UniformSetEqualsBruteForce) {
  for (double skin : {0.0, 0.05, 0.3, 2.0}) {
    const World w = uniform_set(3000, 0.4, 0.6, 0.7, 11);
    expect_matches_brute_force(w, skin, "uniform, skin " + std::to_string(skin));
  }
}

TEST(BroadPhase, ClusteredSetEqualsBruteForce) {
  const World w = clustered_set(3000, 12);
  expect_matches_brute_force(w, 0.1, "clustered");
}

TEST(BroadPhase, PolydisperseRatio10EqualsBruteForce) {
  const World w = polydisperse_set(3000, 13);
  EXPECT_NEAR(*std::max_element(w.particles.radius.begin(), w.particles.radius.end()) /
                  *std::min_element(w.particles.radius.begin(), w.particles.radius.end()),
              10.0, 1e-12);
  expect_matches_brute_force(w, 0.02, "polydisperse");
}

TEST(BroadPhase, FarOutliersKeepEveryPair) {
  const World w = outlier_set(2000, 14);
  const auto want = brute_force(w, 0.05);
  EXPECT_TRUE(std::find(want.begin(), want.end(), Pair(2000, 2001)) != want.end());
  expect_matches_brute_force(w, 0.05, "outliers");
}

TEST(BroadPhase, DegenerateSets) {
  for (std::size_t n : {0, 1, 2}) {
    World w = make_world(n);
    for (std::size_t p = 0; p < n; ++p) set_particle(w, p, 0.5 * p, 0.0, 0.3);
    expect_matches_brute_force(w, 0.1, "n = " + std::to_string(n));
  }
  World same = make_world(60);  // all at one point: every pair, a one-cell grid
  for (std::size_t p = 0; p < 60; ++p) set_particle(same, p, 3.0, -2.0, 0.1);
  expect_matches_brute_force(same, 0.01, "coincident");
  World line = make_world(500);  // a straight row: a grid one cell high
  for (std::size_t p = 0; p < 500; ++p) set_particle(line, p, 0.95 * p, 7.0, 0.5);
  expect_matches_brute_force(line, 0.0, "row");
}

// Random motion in small steps: after every update() every touching pair is a
// candidate (the skin guarantee), and a forced rebuild equals brute force.
void move_and_check(World w, double skin, double step_max, int steps, const std::string& what) {
  auto& P = w.particles;
  const std::size_t n = P.n;
  Rng g{99};
  std::vector<double> vx(n), vy(n);
  for (std::size_t p = 0; p < n; ++p) {
    const double a = g.u(0, 2 * kPi), s = g.u(0, step_max);
    vx[p] = s * std::cos(a), vy[p] = s * std::sin(a);
  }
  BroadPhase bp(skin);
  ContactTable t;
  bp.update(w, t, false);
  std::size_t touching_checked = 0;
  for (int k = 1; k <= steps; ++k) {
    for (std::size_t p = 0; p < n; ++p) {
      // Persistent drift plus noise, kept under step_max per step.
      const double nx = vx[p] + 0.3 * step_max * (g.u() - 0.5), ny = vy[p] + 0.3 * step_max * (g.u() - 0.5);
      const double l = std::hypot(nx, ny), f = l > step_max ? step_max / l : 1.0;
      P.x[p] += f * nx, P.y[p] += f * ny;
    }
    const bool forced = k % 25 == 0;
    bp.update(w, t, false, forced);
    expect_consistent(t, n, false, what);
    const auto cand = pairs_of(t);
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t b = a + 1; b < n; ++b) {
        const double dx = P.x[b] - P.x[a], dy = P.y[b] - P.y[a], reach = P.radius[a] + P.radius[b];
        if (dx * dx + dy * dy >= reach * reach) continue;
        ++touching_checked;
        ASSERT_TRUE(std::binary_search(cand.begin(), cand.end(), Pair(a, b)))
            << what << ": touching pair (" << a << ", " << b << ") missing at step " << k;
      }
    if (forced) {
      ASSERT_TRUE(cand == brute_force(w, skin)) << what << ": forced rebuild at step " << k;
    }
  }
  // The skin was used: rebuilt more than once, but not every step.
  EXPECT_GT(bp.builds(), static_cast<std::size_t>(steps / 25) + 1) << what;
  EXPECT_LT(bp.builds(), static_cast<std::size_t>(steps)) << what;
  EXPECT_GT(touching_checked, static_cast<std::size_t>(steps) * n / 4) << what;
}

TEST(BroadPhase, SkinGuaranteeUnderMotion) {
  move_and_check(uniform_set(1000, 0.4, 0.6, 0.75, 21), 0.1, 0.012, 150, "uniform");
  move_and_check(clustered_set(1000, 22), 0.1, 0.012, 150, "clustered");
  move_and_check(polydisperse_set(1000, 23), 0.05, 0.006, 150, "polydisperse");
}

TEST(BroadPhase, IntactBondsExcludedBrokenBondsReturn) {
  World w = uniform_set(1500, 0.4, 0.6, 0.75, 31);
  const double skin = 0.1;
  const auto all = brute_force(w, skin);
  ASSERT_GT(all.size(), 300u);
  // Two bond tables; every 3rd candidate pair is bonded, some written (j, i).
  w.bonds.resize(2);
  std::set<Pair> bonded;
  for (std::size_t k = 0; k < all.size(); k += 3) {
    auto [a, b] = all[k];
    auto& tab = w.bonds[(k / 3) % 2];
    if (k % 2) std::swap(a, b);
    tab.add(a, b, k, 1.0);
    bonded.insert(all[k]);
  }
  w.bonds[0].add(0, 1, 999999, 1.0);  // a bond between particles out of reach changes nothing
  for (auto& tab : w.bonds) tab.finalize(w.particles.n, false);
  w.breaks.reserve(w.bonds[0].size() + w.bonds[1].size());

  BroadPhase bp(skin);
  ContactTable t;
  bp.update(w, t, false);
  auto got = pairs_of(t);
  EXPECT_TRUE(got == brute_force(w, skin));
  for (const auto& p : got) EXPECT_FALSE(bonded.count(p)) << "bonded pair (" << p.first << ", " << p.second << ")";
  EXPECT_EQ(got.size() + bonded.size(), all.size());

  // Break a few bonds of both tables: nothing moved, but update() rebuilds.
  const Pair back0 = {std::min(w.bonds[0].i[2], w.bonds[0].j[2]), std::max(w.bonds[0].i[2], w.bonds[0].j[2])};
  const Pair back1 = {std::min(w.bonds[1].i[5], w.bonds[1].j[5]), std::max(w.bonds[1].i[5], w.bonds[1].j[5])};
  w.break_bond(0, 2, fracdem::BreakCause::Strain);
  w.break_bond(1, 5, fracdem::BreakCause::Other);
  w.break_bond(1, 5, fracdem::BreakCause::Other);  // twice: recorded once
  EXPECT_EQ(w.broken_count(), 2u);
  EXPECT_FALSE(std::binary_search(got.begin(), got.end(), back0));
  EXPECT_TRUE(bp.update(w, t, false)) << "a break must trigger a rebuild";
  got = pairs_of(t);
  EXPECT_TRUE(std::binary_search(got.begin(), got.end(), back0));
  EXPECT_TRUE(std::binary_search(got.begin(), got.end(), back1));
  EXPECT_TRUE(got == brute_force(w, skin));
  EXPECT_EQ(got.size() + bonded.size() - 2, all.size());
  expect_consistent(t, w.particles.n, false, "after breaks");
  EXPECT_FALSE(bp.update(w, t, false)) << "no new break, nothing moved: no rebuild";
}

}  // namespace

TEST(BroadPhase, ContactHistoryFollowsItsPairAcrossRebuilds) {
  // Four disks in a row, radius 0.5, 0.9 apart: pairs (0,1), (1,2), (2,3).
  World w = make_world(4);
  for (std::size_t p = 0; p < 4; ++p) set_particle(w, p, 0.9 * p, 0, 0.5);
  ContactTable t;
  t.keep_slip = true;
  BroadPhase bp(0.05);
  bp.build(w, t, false);
  ASSERT_EQ(t.size(), 3u);
  ASSERT_EQ(t.slip.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) t.slip[c] = 10.0 + static_cast<double>(t.i[c]);
  // Disk 3 leaves, a new disk position closes the gap to 0 from the left:
  // (2,3) disappears, (0,3) appears; (0,1) and (1,2) keep their history.
  w.particles.x[3] = -0.9;
  bp.build(w, t, false);
  ASSERT_EQ(t.size(), 3u);
  std::set<std::pair<Pair, double>> got;
  for (std::size_t c = 0; c < t.size(); ++c) got.insert({{t.i[c], t.j[c]}, t.slip[c]});
  const std::set<std::pair<Pair, double>> want = {{{0, 1}, 10.0}, {{0, 3}, 0.0}, {{1, 2}, 11.0}};
  EXPECT_EQ(got, want);
  // Without keep_slip nothing is allocated.
  ContactTable plain;
  bp.build(w, plain, false);
  EXPECT_TRUE(plain.slip.empty());
}
