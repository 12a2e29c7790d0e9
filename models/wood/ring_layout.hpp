#pragma once
// The cells of a radial file across one year ring (docs/models/wood.md; Wittel et al.
// "Anisotropic Degradation of Wood", Eq. 13 and Fig. 12).
//
// Softwood cells stand in radial files; neighbouring files are shifted by half a
// cell along R (Gibson & Ashby, Cellular Solids, ch. 10), so the file is cut into
// half cells and a cell spans two of them. Along the ring the half cells have
// widths ½ l_R(x) at their own centres, x ∈ [0, 1] the normalised radial position:
// half q spans [X_q, X_q + ½ l_R(x_q)], x_q its centre over the ring width W. This is
// a fixed point (positions depend on sizes and sizes on positions), found by
// iterating from equal halves; radially small latewood cells take more of them per
// unit x, which resolves the density peak. A cell over halves q, q + 1 has
// l_R = ½ l_R(x_q) + ½ l_R(x_{q+1}), the table's value at its centre to second order.
//
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>


namespace fracdem::wood {

// l_R(x): piecewise linear through (x_k, l_R,k), x ascending, constant beyond the ends.
struct SizeTable {
  std::vector<double> x, size;
  double operator()(double at) const {
    if (at <= x.front()) return size.front();
    if (at >= x.back()) return size.back();
    std::size_t k = 1;
    while (x[k] < at) ++k;
    const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
    return size[k - 1] + w * (size[k] - size[k - 1]);
  }
  // Throws std::invalid_argument naming entry k when the table cannot be used.
  void check() const {
    if (x.size() != size.size() || x.empty()) throw std::invalid_argument("the table needs at least one entry");
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!(size[k] > 0))
        throw std::invalid_argument("entry " + std::to_string(k) + ": size must be positive, found " +
                                    std::to_string(size[k]));
      if (!(x[k] >= 0 && x[k] <= 1))
        throw std::invalid_argument("entry " + std::to_string(k) + ": x must lie in [0, 1], found " +
                                    std::to_string(x[k]));
      if (k > 0 && !(x[k] > x[k - 1]))
        throw std::invalid_argument("entry " + std::to_string(k) + ": x must increase, found " +
                                    std::to_string(x[k]) + " after " + std::to_string(x[k - 1]));
    }
  }
};

struct RingLayout {
  double width = 0;              // W = Σ of the half-cell widths
  std::vector<double> boundary;  // X_0 = 0 < X_1 < … < X_2N = W, the half-cell boundaries
  std::size_t halves() const { return boundary.size() - 1; }
};

// 2 N half cells for N cells per file and ring; throws std::invalid_argument when the
// fixed point does not settle.
inline RingLayout make_ring(const SizeTable& lr, std::size_t cells) {
  if (cells == 0) throw std::invalid_argument("a ring needs at least one cell per file");
  const std::size_t n = 2 * cells;
  std::vector<double> s(n + 1), size(n);
  for (std::size_t q = 0; q <= n; ++q) s[q] = static_cast<double>(q) / n;
  bool converged = false;
  for (int it = 0; it < 10000 && !converged; ++it) {
    double total = 0;
    for (std::size_t q = 0; q < n; ++q) total += size[q] = 0.5 * lr(0.5 * (s[q] + s[q + 1]));
    double acc = 0, change = 0;
    for (std::size_t q = 0; q < n; ++q) {
      acc += size[q];
      const double next = acc / total;
      change = std::max(change, std::fabs(next - s[q + 1]));
      s[q + 1] = next;
    }
    converged = change < 1e-15;
  }
  if (!converged) throw std::invalid_argument("the cells of the ring do not settle: the radial size table varies too fast");
  RingLayout ring;
  ring.boundary.assign(n + 1, 0.0);
  for (std::size_t q = 0; q < n; ++q) ring.boundary[q + 1] = ring.boundary[q] + size[q];
  ring.width = ring.boundary[n];
  return ring;
}

}  // namespace fracdem::wood
