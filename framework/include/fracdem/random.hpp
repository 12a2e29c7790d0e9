#pragma once
// Counter-based random numbers (docs/physics.md "Weibull thresholds"): a value
// depends only on (seed, element id, stream), never on thread count or creation
// order.
// The mixing function is SplitMix64's finaliser applied to a combined key;
// it passes the sample-mean and Kolmogorov–Smirnov checks of tests/framework.

#include <cmath>
#include <cstdint>

#include "fracdem/schema.hpp"

namespace fracdem {

inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in the open interval (0, 1).
inline double uniform01(std::uint64_t seed, std::uint64_t id, std::uint64_t stream = 0) {
  const std::uint64_t h = mix64(mix64(seed ^ mix64(stream)) ^ id);
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

// Weibull P(x) = 1 - exp(-(x/scale)^shape) by inverse transform (Wittel et al. Eq. 7).
inline double weibull_sample(double u, double scale, double shape) {
  return scale * std::pow(-std::log1p(-u), 1.0 / shape);
}

// A threshold per element from a scene distribution: the constant, or a Weibull
// draw keyed on (seed, element id, stream), so it does not depend on thread count.
inline double draw(const Distribution& d, std::uint64_t seed, std::uint64_t id, std::uint64_t stream) {
  if (d.kind == Distribution::Constant) return d.value;
  return weibull_sample(uniform01(seed, id, stream), d.scale, d.shape);
}

}  // namespace fracdem
