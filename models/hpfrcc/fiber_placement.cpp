// Fibre placement (fiber_placement.hpp has the construction and its reasons).

#include "fiber_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fracdem/random.hpp"

namespace fracdem::hpfrcc {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Particle centres bucketed on a square grid, for the nearest centre of a point.
class CentreGrid {
 public:
  CentreGrid(const ParticleState& P, double width, double height, double cell) : P_(P), h_(cell) {
    nx_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(width / h_)));
    ny_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(height / h_)));
    start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
    for (std::size_t p = 0; p < P.n; ++p) ++start_[bucket(P.x[p], P.y[p]) + 1];
    for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
    items_.resize(P.n);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t p = 0; p < P.n; ++p) items_[fill[bucket(P.x[p], P.y[p])]++] = static_cast<std::uint32_t>(p);
  }

  // Nearest centre; ties go to the lower particle index, so the answer does not
  // depend on the bucket order. Rings of buckets grow until the best distance
  // found is within the searched square.
  std::uint32_t nearest(double x, double y) const {
    const std::int64_t bx = clampx(x), by = clampy(y);
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t who = 0;
    for (std::int64_t r = 0;; ++r) {
      for (std::int64_t j = by - r; j <= by + r; ++j) {
        if (j < 0 || j >= ny_) continue;
        for (std::int64_t i = bx - r; i <= bx + r; ++i) {
          if (i < 0 || i >= nx_) continue;
          if (std::max(std::llabs(i - bx), std::llabs(j - by)) != r) continue;  // this ring only
          const std::size_t b = static_cast<std::size_t>(j * nx_ + i);
          for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k) {
            const std::uint32_t p = items_[k];
            const double d = std::hypot(P_.x[p] - x, P_.y[p] - y);
            if (d < best || (d == best && p < who)) best = d, who = p;
          }
        }
      }
      // Every centre outside the searched rings is at least r h away from the point.
      if (best <= static_cast<double>(r) * h_ || (r > nx_ && r > ny_)) return who;
    }
  }

 private:
  std::int64_t clampx(double x) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(x / h_)), 0, nx_ - 1);
  }
  std::int64_t clampy(double y) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(y / h_)), 0, ny_ - 1);
  }
  std::size_t bucket(double x, double y) const { return static_cast<std::size_t>(clampy(y) * nx_ + clampx(x)); }

  const ParticleState& P_;
  double h_;
  std::int64_t nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, items_;
};

}  // namespace

PlacedFiber place_listed_fiber(const ParticleState& P, Vec2 from, Vec2 to, double theta, const std::string& where) {
  auto nearest = [&](Vec2 q) {
    std::uint32_t who = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < P.n; ++p) {
      const double d = std::hypot(P.x[p] - q.x, P.y[p] - q.y);
      if (d < best) best = d, who = static_cast<std::uint32_t>(p);
    }
    return who;
  };
  const std::uint32_t a = nearest(from), b = nearest(to);
  if (a == b)
    throw std::runtime_error(where + ": both ends of the fibre are nearest to particle " + std::to_string(a) +
                             ": a fibre must span at least two particles");
  PlacedFiber f;
  f.i = std::min(a, b), f.j = std::max(a, b), f.theta = theta;
  f.phi = std::atan2(to.y - from.y, to.x - from.x);
  f.cx = 0.5 * (from.x + to.x), f.cy = 0.5 * (from.y + to.y);
  f.rest_length = std::hypot(P.x[b] - P.x[a], P.y[b] - P.y[a]);
  return f;
}

double isotropic_kept_fraction(double cell, double length) {
  const double c = cell / length;
  return c >= 1 ? 0.0 : std::sqrt(1 - c * c);
}

FiberStats place_fibers(const FiberSpec& s, double width, double height, double area,
                        const std::function<bool(double, double)>& in_material, const ParticleState& P,
                        std::uint64_t seed, const std::string& where, std::vector<PlacedFiber>& out) {
  FiberStats st;
  st.area = area;
  out.clear();
  if (!(s.volume_fraction > 0)) return st;
  const double n_real = s.volume_fraction * area / (s.width * s.length);
  if (n_real > 1e8)
    throw std::runtime_error(where + ".fiber_volume_fraction: " + std::to_string(s.volume_fraction) + " asks for " +
                             std::to_string(n_real) + " fibres; at most 1e8");
  st.thrown = static_cast<std::size_t>(std::llround(n_real));
  out.reserve(st.thrown);
  const CentreGrid grid(P, width, height, s.cell);
  for (std::size_t k = 0; k < st.thrown; ++k) {
    double theta = 0;
    switch (s.inclination) {
      case Inclination::Isotropic: theta = std::asin(uniform01(seed, k, kFiberStream)); break;
      case Inclination::Planar: theta = 0; break;
      case Inclination::Fixed: theta = s.angle; break;
    }
    const double l2d = s.length * std::cos(theta);
    if (!(l2d > s.cell)) {
      ++st.short_dropped;
      continue;
    }
    const double phi = kPi * uniform01(seed, k, kFiberStream + 1);
    const double hx = 0.5 * l2d * std::cos(phi), hy = 0.5 * l2d * std::sin(phi);
    bool placed = false;
    for (int attempt = 0; attempt < kMaxPositionDraws && !placed; ++attempt) {
      if (attempt > 0) ++st.position_redraws;
      const std::uint64_t stream = kFiberStream + 2 + 2 * static_cast<std::uint64_t>(attempt);
      const double cx = width * uniform01(seed, k, stream), cy = height * uniform01(seed, k, stream + 1);
      if (!in_material(cx - hx, cy - hy) || !in_material(cx + hx, cy + hy)) continue;
      const std::uint32_t a = grid.nearest(cx - hx, cy - hy), b = grid.nearest(cx + hx, cy + hy);
      if (a == b) continue;
      const double l0 = std::hypot(P.x[b] - P.x[a], P.y[b] - P.y[a]);
      if (!(l0 > s.cell)) continue;
      out.push_back(PlacedFiber{std::min(a, b), std::max(a, b), theta, phi, cx, cy, l0});
      placed = true;
    }
    if (!placed)
      throw std::runtime_error(where + ": fibre " + std::to_string(k) + " (projected length " +
                               std::to_string(l2d) + " m) found no position in " + std::to_string(kMaxPositionDraws) +
                               " draws with both ends in the specimen and more than one cell apart: the specimen "
                               "is too small for fiber_length");
  }
  st.placed = out.size();
  st.placed_fraction = static_cast<double>(st.placed) * s.width * s.length / area;
  return st;
}

}  // namespace fracdem::hpfrcc
