// Wittel et al. Eq. 12 in small (issue 6): the dense-regime exponent β of ⟨L⟩ ∝ ε^−β agrees
// with α/(α+2) from the sparse-regime α, within the scatter of the realisations.
// The study (scripts/study_transverse_ply.py, docs/models/transverse_ply.md) does it
// at the paper's size: n_x = 800, α = 8.7 ± 1.1, β = 0.70 ± 0.27, α/(α+2) = 0.81 ± 0.02.
// Here: four realisations of a ply half as long (n_x = 400, 20 s each on one core),
// to ε = 0.02 (the crack events end by then). And the fit itself on exact power laws.

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "harness.hpp"
#include "transverse_ply/segment_scaling.hpp"

namespace fs = std::filesystem;
using fracdem::transverse_ply::segment_scaling;

TEST(SegmentScaling, RecoversExactPowerLaws) {
  // ⟨L⟩ = L / (N + 1) events placed on ε^−6 above 3 t and on ε^−0.75 below.
  const double t = 10, c = 3;
  std::vector<double> eps, n, len;
  eps.push_back(0.001), n.push_back(0), len.push_back(700);
  double e = 0.005;
  const double e_cross = 0.005 * std::pow(700.0 / 2 / (c * t), 1.0 / 6);  // where the sparse law reaches 3 t
  for (int k = 1; k <= 40; ++k, e *= 1.03) {
    const double l = e < e_cross ? 350 * std::pow(e / 0.005, -6.0) : c * t * std::pow(e / e_cross, -0.75) * 0.999;
    eps.push_back(e), n.push_back(k), len.push_back(l);
  }
  const auto s = segment_scaling(eps, n, len, t, c);
  EXPECT_NEAR(s.alpha, 6.0, 1e-9);
  EXPECT_NEAR(s.beta, 0.75, 1e-9);
  EXPECT_GE(s.sparse, 3u);
  EXPECT_GE(s.dense, 3u);
  // Load steps without a new crack are not events.
  eps.insert(eps.begin() + 5, eps[4]), n.insert(n.begin() + 5, n[4]), len.insert(len.begin() + 5, len[4]);
  EXPECT_NEAR(segment_scaling(eps, n, len, t, c).alpha, 6.0, 1e-9);
}

TEST(SegmentScaling, DenseExponentAgreesWithAlphaOverAlphaPlusTwo) {
  std::vector<double> alpha, beta, predicted;
  for (int seed = 1; seed <= 4; ++seed) {
    fracdem::SceneOptions o;
    o.set = {"model.nx=400", "quasi_static.max_strain=0.02", "output=[{type: csv, every: 1, breaks: false}]"};
    o.seed = seed;
    auto b = fracdem::test::build(fracdem::test::source_file("scenes/transverse_ply.yaml"), o);
    const fs::path dir = fs::temp_directory_path() / ("fracdem_scaling_" + std::to_string(seed));
    const auto r = fracdem::test::run_quiet(b, dir.string());
    ASSERT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
    const auto t = fracdem::test::read_csv((dir / "observables.csv").string());
    const auto s = segment_scaling(t["strain"], t["segmentation_cracks"], t["mean_segment_length"], 10.0);
    fs::remove_all(dir);
    ASSERT_GE(s.sparse, 3u) << "seed " << seed;
    ASSERT_GE(s.dense, 3u) << "seed " << seed;
    alpha.push_back(s.alpha), beta.push_back(s.beta), predicted.push_back(s.alpha / (s.alpha + 2));
  }
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x;
    return m / v.size();
  };
  auto sd = [&](const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / (v.size() - 1));
  };
  std::printf("alpha = %.2f ± %.2f, beta = %.2f ± %.2f, alpha/(alpha+2) = %.2f ± %.2f\n", mean(alpha), sd(alpha),
              mean(beta), sd(beta), mean(predicted), sd(predicted));
  // The sparse regime is steep (the ply's strength is far narrower than a bond's:
  // α ≫ m = 4), the dense one shallow.
  EXPECT_GT(mean(alpha), 3.0);
  EXPECT_GT(mean(beta), 0.2);
  EXPECT_LT(mean(beta), 1.5);
  EXPECT_LE(std::fabs(mean(beta) - mean(predicted)), sd(beta) + sd(predicted))
      << "beta " << mean(beta) << " ± " << sd(beta) << ", alpha/(alpha+2) " << mean(predicted) << " ± " << sd(predicted)
      << ", alpha " << mean(alpha) << " ± " << sd(alpha);
}
