#include "stability.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fracdem/random.hpp"

namespace fracdem {

ModeEstimate estimate_highest_frequency(World& w, const std::function<void()>& forces, int iterations,
                                        std::uint64_t seed) {
  ModeEstimate est;
  auto& P = w.particles;
  const std::size_t n = P.n;
  const bool rot = P.has_rotations;
  const int ncomp = rot ? 3 : 2;
  if (n == 0) return est;
  // Coordinates in blocks: x, y, θ. Inverse "mass" per coordinate; 0 = prescribed.
  auto inv = [&](int c, std::size_t p) {
    return c == 0 ? P.inv_mass_x[p] : c == 1 ? P.inv_mass_y[p] : P.inv_inertia[p];
  };
  auto pos = [&](int c) -> std::vector<double>& { return c == 0 ? P.x : c == 1 ? P.y : P.theta; };
  auto frc = [&](int c) -> std::vector<double>& { return c == 0 ? P.fx : c == 1 ? P.fy : P.torque; };

  std::vector<double> x0[3], f0[3], u[3];
  double rmin = HUGE_VAL;
  for (std::size_t p = 0; p < n; ++p)
    if (P.radius[p] > 0) rmin = std::min(rmin, P.radius[p]);
  if (!std::isfinite(rmin)) rmin = 1.0;
  forces();
  for (int c = 0; c < ncomp; ++c) {
    x0[c] = pos(c);
    f0[c] = frc(c);
    u[c].assign(n, 0.0);
    for (std::size_t p = 0; p < n; ++p)
      if (inv(c, p) != 0.0) u[c][p] = 2.0 * uniform01(seed, p, static_cast<std::uint32_t>(c)) - 1.0;
  }
  // Work in mass-scaled coordinates q = M^½ u, where the iteration matrix
  // M^-½ K M^-½ is symmetric: then |K̃ q| / |q| → λ_max from below.
  auto normalise = [&]() {
    double s = 0;
    for (int c = 0; c < ncomp; ++c)
      for (std::size_t p = 0; p < n; ++p) s += u[c][p] * u[c][p];
    s = std::sqrt(s);
    if (s > 0)
      for (int c = 0; c < ncomp; ++c)
        for (double& v : u[c]) v /= s;
    return s;
  };
  if (normalise() == 0) {  // everything prescribed
    for (int c = 0; c < ncomp; ++c) frc(c) = f0[c];
    return est;
  }
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    // Displacement δx = ε M^-½ q, small against the smallest particle: the
    // largest coordinate change is 1e-7 r_min (angles: 1e-7 rad).
    double umax = 0;
    for (int c = 0; c < ncomp; ++c)
      for (std::size_t p = 0; p < n; ++p) umax = std::max(umax, std::fabs(u[c][p]) * std::sqrt(inv(c, p)) * (c == 2 ? 1.0 : 1.0 / rmin));
    if (!(umax > 0)) break;
    const double eps = 1e-7 / umax;
    for (int c = 0; c < ncomp; ++c) {
      auto& X = pos(c);
      for (std::size_t p = 0; p < n; ++p) X[p] = x0[c][p] + eps * u[c][p] * std::sqrt(inv(c, p));
    }
    forces();
    // K̃ q = −M^-½ (F(x + δx) − F(x)) / ε
    double num = 0;
    for (int c = 0; c < ncomp; ++c) {
      const auto& F = frc(c);
      for (std::size_t p = 0; p < n; ++p) {
        const double kq = -(F[p] - f0[c][p]) * std::sqrt(inv(c, p)) / eps;
        num += u[c][p] * kq;
        u[c][p] = kq;
      }
    }
    lambda = std::max(lambda, num);  // Rayleigh quotient of the normalised q
    est.iterations = it + 1;
    if (normalise() == 0) break;
  }
  // Where the mode lives: the largest mass-scaled amplitude.
  double best = -1;
  for (int c = 0; c < ncomp; ++c)
    for (std::size_t p = 0; p < n; ++p)
      if (std::fabs(u[c][p]) > best) best = std::fabs(u[c][p]), est.particle = p, est.rotation = c == 2;
  for (int c = 0; c < ncomp; ++c) pos(c) = x0[c];
  forces();  // every derived quantity (contact slots, wall totals) back to the state's
  est.x = P.x[est.particle], est.y = P.y[est.particle];
  est.omega_max = lambda > 0 ? std::sqrt(lambda) : 0.0;
  return est;
}

}  // namespace fracdem
