#pragma once
// Scaling of the mean segment length with strain (Wittel et al. Eq. 12,
// docs/models/transverse_ply.md):
// ⟨L⟩ ∝ ε^−α while cracks form independently (sparse regime) and ⟨L⟩ ∝ ε^−β,
// β = α/(α+2) predicted, once they form between existing ones (dense regime).
// The rule, the same as scripts/study_transverse_ply.py's: the events are the load
// steps at which N_seg grows, with ⟨L⟩ after the step; sparse: events with
// ⟨L⟩ ≥ c t, dense: events with ⟨L⟩ < c t (t the ply thickness, c = 3 by
// default); each is a least-squares line of log ⟨L⟩ against log ε. A regime with
// fewer than 3 events, or no spread in ε, has no fit (NaN).

#include <cmath>
#include <cstddef>
#include <vector>

namespace fracdem::transverse_ply {

struct SegmentScaling {
  double alpha = NAN, beta = NAN;   // the two exponents
  std::size_t sparse = 0, dense = 0;  // events in each regime
};

// Slope of y against x by least squares; NaN for fewer than 3 points or no spread.
inline double ls_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 3) return NAN;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  const double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : NAN;
}

// strain, segmentation_cracks and mean_segment_length per load step, as written
// to observables.csv; thickness t; boundary c.
inline SegmentScaling segment_scaling(const std::vector<double>& strain, const std::vector<double>& cracks,
                                      const std::vector<double>& mean_length, double thickness, double c = 3.0) {
  std::vector<double> xs, ys, xd, yd;
  for (std::size_t k = 1; k < cracks.size(); ++k) {
    if (!(cracks[k] > cracks[k - 1]) || !(strain[k] > 0)) continue;
    const bool sparse = mean_length[k] >= c * thickness;
    (sparse ? xs : xd).push_back(std::log(strain[k]));
    (sparse ? ys : yd).push_back(std::log(mean_length[k]));
  }
  SegmentScaling s;
  s.sparse = xs.size();
  s.dense = xd.size();
  s.alpha = -ls_slope(xs, ys);
  s.beta = -ls_slope(xd, yd);
  return s;
}

}  // namespace fracdem::transverse_ply
