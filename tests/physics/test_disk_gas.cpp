// Energy of a dense gas of polydisperse disks under velocity Verlet (docs/physics.md
// "Hertz contact of disks", "Velocity Verlet"): 300 disks (random_disks, radii 0.3 to
// 0.5 on a unit grid, packing fraction about 0.5) with random velocities in a box of
// four half-plane walls, frictionless undamped Hertz contact between the disks and
// with the walls. Every force is minus the gradient of the Hertz energy
// (8/15) E* √R* δ^(5/2), so the gas is a Hamiltonian system, and kinetic plus
// potential energy (the walls' included) is what the symplectic scheme must keep.
//
// What Verlet does to it, and the bound. During a contact the relative motion is an
// oscillator of frequency ω² = (dF/dδ)/m_eff = (3/2) K √δ / m_eff, K = (4/3) E* √R*
// (against a wall: R* = r, the wall law's E*, m instead of m_eff). For a harmonic
// mode Verlet conserves exactly the shadow energy ½ v² + ½ ω² x² (1 − (ωΔt)²/4), so
// the true energy exceeds it by (ωΔt)²/4 times the mode's potential energy. At t = 0
// no disk touches anything, so E(0) is the shadow energy, and
//   |E(t) − E(0)| ≤ (ω_max Δt)²/4 · max_t PE(t)
// with ω_max the largest contact frequency met during the run (measured from the
// overlaps of every step) and PE the Hertz energy of all contacts. On top of this
// band, a contact that begins or ends between two steps (where the Hertz force is
// not smooth, F ∝ δ^(3/2)) leaves a small residual of random sign in the shadow
// energy: measured for a head-on pair, its rms is 6e-4 of the collision energy at
// Δt = t_c/20 and falls by 5.8 per halving of Δt (Δt^2.5; tests/physics/test_hertz.cpp
// finds restitution 1 within 1e-6 at t_c/4000). Over the some 4000 collisions of a run
// these residuals add up as a random walk, a slow wandering of E that the band formula
// does not contain and that is most of the largest error here. With it the largest
// error still stays below the bound, by a factor of 3.4 at Δt and 3.6 at Δt/2 in this
// scene (1.8 to 4.7 over five initial states tried), but it is a noisy statistic: its
// ratio between Δt and Δt/2 ranged from 2.8 to 11 over thirteen initial states.
//
// The Δt² check therefore looks at the band itself: E(t) minus its moving average over
// kWindow = 0.05 (about five contact durations; the walk moves by the residuals of
// some 40 collisions in that time, a few per cent of the band) keeps the oscillation
// of the contacts and drops the walk. Its rms must shrink by 2² = 4 when Δt is halved:
// over thirteen initial states the ratio was 3.76 to 4.39, so [3, 5.5] leaves room for
// other states and catches a first-order error (2) or one that does not depend on Δt
// (1). The largest total error must also shrink by at least 2 (between Δt² and Δt^2.5
// expected; an error that does not depend on Δt would not).
//
// The checks must be able to fail: the same runs record the energy as it would be
// with Wittel et al.'s misprinted prefactor in the stored energy (3/4 in place of 4/3: the
// potential energy times 9/16) and with the walls' energy left out, and the same
// verdict must reject both.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <vector>

#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::num;

namespace {

constexpr int kNx = 20, kNy = 15;        // 300 disks, box [0, 20] × [0, 15]
constexpr double kE = 2.0e6, kNu = 0.3;  // disks and walls
constexpr double kT = 6.0;               // simulated time of each run: about 30 collisions per disk
constexpr double kDt = 2.0e-4;           // coarse step: ω_max Δt ≈ 0.15, a typical collision lasts 50 steps
constexpr double kWindow = 0.05;         // moving average that separates the band from the walk

std::string gas(double dt) {
  const std::string mat = ", E: " + num(kE) + ", nu: " + num(kNu) + "}";
  return "fracdem: 1\nseed: 17\n"
         "model: {type: random_disks, nx: " + std::to_string(kNx) + ", ny: " + std::to_string(kNy) +
         ", spacing: 1.0, r_min: 0.3, r_max: 0.5, density: 1.0, jitter: 0.8}\n"
         "contacts: [{type: hertz_disk" + mat + "]\n"
         "walls:\n"
         "  - {type: half_plane, point: [0, 0], normal: [1, 0]" + mat + "\n"
         "  - {type: half_plane, point: [" + std::to_string(kNx) + ", 0], normal: [-1, 0]" + mat + "\n"
         "  - {type: half_plane, point: [0, 0], normal: [0, 1]" + mat + "\n"
         "  - {type: half_plane, point: [0, " + std::to_string(kNy) + "], normal: [0, -1]" + mat + "\n"
         "integrator: {type: velocity_verlet, dt: " + num(dt) + "}\n"
         "stop: {max_steps: 1}\n";
}

// Statistics of one energy record E(t_k), relative to E(0).
struct Band {
  double max_err = 0;   // max |E(t) − E(0)| / E(0)
  double fast_rms = 0;  // rms of E(t) minus its moving average over kWindow, / E(0)
  double slow_max = 0;  // max |moving average − E(0)| / E(0): the walk
};

Band band_of(const std::vector<double>& e, double dt) {
  Band b;
  const long n = static_cast<long>(e.size()), h = std::lround(0.5 * kWindow / dt);
  std::vector<double> pre(n + 1, 0.0);
  for (long k = 0; k < n; ++k) {
    pre[k + 1] = pre[k] + (e[k] - e[0]);
    b.max_err = std::max(b.max_err, std::fabs(e[k] - e[0]) / e[0]);
  }
  double sum2 = 0;
  long count = 0;
  for (long k = h; k + h < n; ++k) {
    const double average = (pre[k + h + 1] - pre[k - h]) / (2 * h + 1);
    const double fast = e[k] - e[0] - average;
    sum2 += fast * fast, ++count;
    b.slow_max = std::max(b.slow_max, std::fabs(average) / e[0]);
  }
  b.fast_rms = std::sqrt(sum2 / count) / e[0];
  return b;
}

struct GasRun {
  Band right, prefactor, no_walls;  // as computed; PE × 9/16; the walls' energy left out
  double omega_max = 0, pe_max = 0, e0 = 0, collisions_per_disk = 0;
  long steps = 0;
  double bound() const { return 0.25 * std::pow(omega_max * kT / steps, 2) * pe_max / e0; }
};

GasRun run(double dt) {
  auto b = build(gas(dt));
  auto& sim = *b.sim;
  auto& P = b.world().particles;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t p = 0; p < P.n; ++p) P.vx[p] = u(rng), P.vy[p] = u(rng);
  sim.prepare();
  const auto& C = b.world().contacts;
  const double es_pair = kE / (2 * (1 - kNu * kNu)), es_wall = kE / (1 - kNu * kNu);
  GasRun r;
  r.steps = std::lround(kT / dt);
  std::vector<double> right, prefactor, no_walls;
  std::vector<std::uint64_t> touching, before, fresh;
  double w2max = 0, onsets = 0;
  for (long s = 0; s <= r.steps; ++s) {
    if (s > 0) sim.step();
    // Contact frequencies: disk pairs from the contact table, walls from the geometry
    // (which also gives the walls' energy).
    for (std::size_t c = 0; c < C.size(); ++c) {
      const double d = C.overlap[c];
      if (d <= 0) continue;
      const std::uint32_t i = C.i[c], j = C.j[c];
      const double rs = P.radius[i] * P.radius[j] / (P.radius[i] + P.radius[j]);
      const double meff = P.mass[i] * P.mass[j] / (P.mass[i] + P.mass[j]);
      w2max = std::max(w2max, 1.5 * (4.0 / 3.0) * es_pair * std::sqrt(rs) * std::sqrt(d) / meff);
    }
    double wall_energy = 0;
    for (std::size_t p = 0; p < P.n; ++p)
      for (double gap : {P.x[p], kNx - P.x[p], P.y[p], kNy - P.y[p]}) {
        const double d = P.radius[p] - gap;
        if (d <= 0) continue;
        w2max = std::max(w2max, 1.5 * (4.0 / 3.0) * es_wall * std::sqrt(P.radius[p]) * std::sqrt(d) / P.mass[p]);
        wall_energy += 8.0 / 15.0 * es_wall * std::sqrt(P.radius[p]) * d * d * std::sqrt(d);
      }
    const double ke = sim.kinetic_energy(), pe = sim.potential_energy();
    r.pe_max = std::max(r.pe_max, pe);
    right.push_back(ke + pe);
    prefactor.push_back(ke + 9.0 / 16.0 * pe);
    no_walls.push_back(ke + pe - wall_energy);
    // Collisions: pairs that touch now and did not at the last look (every 4 steps;
    // a contact lasts some 50 coarse steps).
    if (s % 4 == 0) {
      touching.clear();
      for (std::size_t c = 0; c < C.size(); ++c)
        if (C.overlap[c] > 0) touching.push_back(std::uint64_t{C.i[c]} << 32 | C.j[c]);
      std::sort(touching.begin(), touching.end());
      fresh.clear();
      std::set_difference(touching.begin(), touching.end(), before.begin(), before.end(), std::back_inserter(fresh));
      onsets += static_cast<double>(fresh.size());
      before.swap(touching);
    }
  }
  r.e0 = right.front();
  r.omega_max = std::sqrt(w2max);
  r.collisions_per_disk = 2 * onsets / P.n;  // each collision involves two disks
  r.right = band_of(right, dt);
  r.prefactor = band_of(prefactor, dt);
  r.no_walls = band_of(no_walls, dt);
  return r;
}

// What the energy of a conservative system under Verlet must satisfy: empty when it
// does, otherwise what failed.
std::string verdict(const Band& coarse, const Band& fine, double bound_coarse, double bound_fine) {
  std::string why;
  if (!(coarse.max_err < bound_coarse)) why += " coarse error above (omega_max dt)^2/4 max PE;";
  if (!(fine.max_err < bound_fine)) why += " fine error above (omega_max dt)^2/4 max PE;";
  const double band_ratio = coarse.fast_rms / fine.fast_rms;
  if (!(band_ratio > 3.0 && band_ratio < 5.5)) why += " band ratio " + num(band_ratio) + " outside [3, 5.5];";
  if (!(coarse.max_err > 2 * fine.max_err)) why += " the largest error does not shrink by 2;";
  return why;
}

}  // namespace

TEST(DiskGas, VerletKeepsTheEnergyOfADenseHertzGasInASecondOrderBand) {
  const GasRun coarse = run(kDt), fine = run(kDt / 2);
  std::printf("E0 = %.6g, %.0f collisions per disk, largest potential energy %.3g E0 (coarse run)\n", coarse.e0,
              coarse.collisions_per_disk, coarse.pe_max / coarse.e0);
  for (const auto* r : {&coarse, &fine})
    std::printf("dt = %.1e (%ld steps): omega_max dt = %.3f, max |dE|/E0 = %.3e (bound %.3e), band rms %.3e, "
                "walk %.3e; Wittel et al.'s prefactor: %.3e, no wall energy: %.3e\n",
                kT / r->steps, r->steps, r->omega_max * kT / r->steps, r->right.max_err, r->bound(),
                r->right.fast_rms, r->right.slow_max, r->prefactor.max_err, r->no_walls.max_err);
  std::printf("ratios coarse/fine: band rms %.3f, max error %.3f, walk %.3f\n",
              coarse.right.fast_rms / fine.right.fast_rms, coarse.right.max_err / fine.right.max_err,
              coarse.right.slow_max / fine.right.slow_max);

  // A dense gas: many collisions per disk, and a real share of the energy in contacts.
  EXPECT_GT(coarse.collisions_per_disk, 20);
  EXPECT_GT(coarse.pe_max / coarse.e0, 0.01);
  EXPECT_GT(coarse.right.max_err, 0.0);
  EXPECT_EQ(verdict(coarse.right, fine.right, coarse.bound(), fine.bound()), "");
  // The same verdict rejects energies that are not the one the forces conserve.
  const std::string p = verdict(coarse.prefactor, fine.prefactor, coarse.bound(), fine.bound());
  const std::string w = verdict(coarse.no_walls, fine.no_walls, coarse.bound(), fine.bound());
  std::printf("verdict with Wittel et al.'s prefactor:%s\nverdict without the wall energy:%s\n", p.c_str(), w.c_str());
  EXPECT_NE(p, "");
  EXPECT_NE(w, "");
}
