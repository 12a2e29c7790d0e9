// Weibull thresholds, Wittel et al. Eq. 7 / docs/physics.md "Weibull thresholds": sample mean,
// Kolmogorov–Smirnov, thread-count independence, and the breaking rule (Wittel et al. Eq. 10)
// applied with them.

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fracdem/random.hpp"
#include "harness.hpp"

using fracdem::test::build;
using fracdem::test::lattice;

namespace {
constexpr double kScale = 0.02, kShape = 4.0;
double cdf(double x) { return 1.0 - std::exp(-std::pow(x / kScale, kShape)); }
}  // namespace

TEST(Weibull, SampleMeanIsScaleTimesGamma) {
  const std::size_t n = 200000;
  double sum = 0, sum2 = 0;
  for (std::size_t id = 0; id < n; ++id) {
    const double x = fracdem::weibull_sample(fracdem::uniform01(42, id, 1), kScale, kShape);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double expected = kScale * std::tgamma(1.0 + 1.0 / kShape);
  // Four standard errors: a correct generator fails this about once in 16000 seeds.
  EXPECT_NEAR(mean, expected, 4.0 * sd / std::sqrt(double(n)));
  // Variance too: τ² (Γ(1+2/m) - Γ(1+1/m)²).
  const double var = kScale * kScale * (std::tgamma(1 + 2 / kShape) - std::pow(std::tgamma(1 + 1 / kShape), 2));
  EXPECT_NEAR(sd * sd, var, 0.02 * var);
}

TEST(Weibull, KolmogorovSmirnovAtOnePercent) {
  for (std::uint64_t seed : {1ull, 2ull, 12345ull}) {
    const std::size_t n = 20000;
    std::vector<double> x(n);
    for (std::size_t id = 0; id < n; ++id)
      x[id] = fracdem::weibull_sample(fracdem::uniform01(seed, id, 7), kScale, kShape);
    std::sort(x.begin(), x.end());
    double d = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double f = cdf(x[k]);
      d = std::max({d, f - double(k) / n, double(k + 1) / n - f});
    }
    // Critical value of the KS statistic at 1 %: 1.628 / sqrt(n) for large n.
    EXPECT_LT(d, 1.628 / std::sqrt(double(n))) << "seed " << seed;
  }
}

TEST(Weibull, DifferentSeedsAndStreamsAreIndependent) {
  // Correlation of U(seed 1) and U(seed 2) over the same ids, and of two streams.
  const std::size_t n = 100000;
  double sa = 0, sb = 0, sab = 0, sc = 0, sac = 0;
  for (std::size_t id = 0; id < n; ++id) {
    const double a = fracdem::uniform01(1, id, 0) - 0.5, b = fracdem::uniform01(2, id, 0) - 0.5,
                 c = fracdem::uniform01(1, id, 1) - 0.5;
    sa += a, sb += b, sab += a * b, sc += c, sac += a * c;
  }
  // Correlation of independent uniforms has standard error 1/sqrt(n); allow 4.
  const double var = 1.0 / 12;
  EXPECT_LT(std::fabs(sab / n / var), 4.0 / std::sqrt(double(n)));
  EXPECT_LT(std::fabs(sac / n / var), 4.0 / std::sqrt(double(n)));
}

namespace {
// A lattice strained affinely by eps along x: horizontal bonds get strain eps
// (to first order), so the fraction that breaks is the Weibull CDF at eps.
std::vector<std::uint64_t> broken_under_affine_strain(double eps, int threads, double& horizontal_fraction,
                                                      std::size_t& horizontal) {
  omp_set_num_threads(threads);
  auto b = build(lattice(80, 60) +
                 "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}}]\n"
                 "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] *= 1.0 + eps;
  b.sim->compute_forces();
  b.sim->check_fracture();
  const auto& t = b.world().bonds[0];
  std::size_t hb = 0;
  horizontal = 0;
  std::vector<std::uint64_t> ids;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const bool h = std::fabs(P.y0[t.i[k]] - P.y0[t.j[k]]) < 1e-9;
    horizontal += h;
    if (t.broken[k]) {
      ids.push_back(t.id[k]);
      if (h) ++hb;
    }
  }
  horizontal_fraction = double(hb) / horizontal;
  omp_set_num_threads(1);
  return ids;
}
}  // namespace

TEST(Weibull, BrokenFractionUnderUniformStrainFollowsTheCdf) {
  const double eps = 0.02;  // P(eps) = 1 - 1/e = 0.632 for the horizontal bonds
  double frac;
  std::size_t nh;
  broken_under_affine_strain(eps, 1, frac, nh);
  const double p = cdf(eps);
  // Binomial standard error sqrt(p(1-p)/n) with n = 4740 horizontal bonds; allow 4.
  EXPECT_NEAR(frac, p, 4.0 * std::sqrt(p * (1 - p) / nh));
}

TEST(Weibull, ThresholdsAreIdenticalForOneAndTwoThreads) {
  double f1, f2;
  std::size_t n1, n2;
  const auto a = broken_under_affine_strain(0.018, 1, f1, n1);
  const auto b = broken_under_affine_strain(0.018, 2, f2, n2);
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);
}

TEST(BreakingRule, CompressionNeverBreaks) {
  auto b = build(lattice(20, 10) + "fracture: [{type: strain_rotation, eps_max: 0.01}]\n"
                 "integrator: {type: velocity_verlet, dt: 0.01}\nstop: {max_steps: 1}\n");
  auto& P = b.world().particles;
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] *= 0.5, P.y[p] *= 0.5;  // 50 % compression
  b.sim->compute_forces();
  EXPECT_EQ(b.sim->check_fracture(), 0u);
  // Just above a constant threshold every bond breaks, cause "strain".
  for (std::size_t p = 0; p < P.n; ++p) P.x[p] = P.x0[p] * 1.0101, P.y[p] = P.y0[p] * 1.0101;
  b.sim->compute_forces();
  EXPECT_EQ(b.sim->check_fracture(), b.world().bonds[0].size());
  for (auto& e : b.world().breaks) EXPECT_EQ(e.cause, fracdem::BreakCause::Strain);
}
