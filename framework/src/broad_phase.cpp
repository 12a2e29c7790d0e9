#include "broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace fracdem {

bool BroadPhase::update(const World& w, ContactTable& table, bool rotations, bool force) {
  const auto& P = w.particles;
  bool need = force || builds_ == 0 || x_at_build_.size() != P.n || w.broken_count() != breaks_at_build_;
  if (!need) {
    // Half the skin: two particles moving towards each other close the gap by at most a skin.
    const double limit = 0.25 * skin_ * skin_;
    for (std::size_t p = 0; p < P.n && !need; ++p) {
      const double dx = P.x[p] - x_at_build_[p], dy = P.y[p] - y_at_build_[p];
      need = dx * dx + dy * dy > limit;
    }
  }
  if (need) build(w, table, rotations);
  return need;
}

void BroadPhase::build_exclusions(const World& w) {
  const std::size_t n = w.particles.n;
  excl_offset_.assign(n + 1, 0);
  for (auto& t : w.bonds)
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) ++excl_offset_[t.i[b] + 1], ++excl_offset_[t.j[b] + 1];
  for (std::size_t p = 0; p < n; ++p) excl_offset_[p + 1] += excl_offset_[p];
  excl_.resize(excl_offset_[n]);
  scratch_.assign(excl_offset_.begin(), excl_offset_.end() - 1);
  for (auto& t : w.bonds)
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) excl_[scratch_[t.i[b]]++] = t.j[b], excl_[scratch_[t.j[b]]++] = t.i[b];
  for (std::size_t p = 0; p < n; ++p) std::sort(excl_.begin() + excl_offset_[p], excl_.begin() + excl_offset_[p + 1]);
}

bool BroadPhase::bonded(std::uint32_t a, std::uint32_t b) const {
  const auto* first = excl_.data() + excl_offset_[a];
  const auto* last = excl_.data() + excl_offset_[a + 1];
  return std::binary_search(first, last, b);
}

void BroadPhase::build(const World& w, ContactTable& table, bool rotations) {
  const auto& P = w.particles;
  const std::size_t n = P.n;
  ++builds_;
  breaks_at_build_ = w.broken_count();
  x_at_build_.assign(P.x.begin(), P.x.end());
  y_at_build_.assign(P.y.begin(), P.y.end());
  build_exclusions(w);
  table.begin_rebuild();
  if (n == 0) {
    table.finalize(0, rotations);
    return;
  }

  double xmin = P.x[0], xmax = P.x[0], ymin = P.y[0], ymax = P.y[0], rmax = 0;
  for (std::size_t p = 0; p < n; ++p) {
    xmin = std::min(xmin, P.x[p]), xmax = std::max(xmax, P.x[p]);
    ymin = std::min(ymin, P.y[p]), ymax = std::max(ymax, P.y[p]);
    rmax = std::max(rmax, P.radius[p]);
  }
  // A cell holds any partner within reach: side ≥ 2 rmax + skin. Fragments flying
  // far apart would make the grid huge; cap it at about 4 cells per particle.
  double h = std::max(2 * rmax + skin_, 1e-300);
  auto cells_for = [&](double side) {
    return std::make_pair(static_cast<std::size_t>((xmax - xmin) / side) + 1,
                          static_cast<std::size_t>((ymax - ymin) / side) + 1);
  };
  auto [ncx, ncy] = cells_for(h);
  while (static_cast<double>(ncx) * static_cast<double>(ncy) > 4.0 * n + 16) {
    h *= 1.5;
    std::tie(ncx, ncy) = cells_for(h);
  }
  const std::size_t ncells = ncx * ncy;
  cell_of_.resize(n);
  cell_start_.assign(ncells + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t cx = static_cast<std::size_t>((P.x[p] - xmin) / h);
    const std::size_t cy = static_cast<std::size_t>((P.y[p] - ymin) / h);
    cell_of_[p] = static_cast<std::uint32_t>(std::min(cy, ncy - 1) * ncx + std::min(cx, ncx - 1));
    ++cell_start_[cell_of_[p] + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  scratch_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t p = 0; p < n; ++p) cell_items_[scratch_[cell_of_[p]]++] = static_cast<std::uint32_t>(p);

  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t cx = cell_of_[a] % ncx, cy = cell_of_[a] / ncx;
    scratch_.clear();
    for (std::size_t yy = cy ? cy - 1 : 0; yy <= std::min(cy + 1, ncy - 1); ++yy)
      for (std::size_t xx = cx ? cx - 1 : 0; xx <= std::min(cx + 1, ncx - 1); ++xx) {
        const std::size_t c = yy * ncx + xx;
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::uint32_t b = cell_items_[k];
          if (b <= a) continue;
          const double dx = P.x[b] - P.x[a], dy = P.y[b] - P.y[a];
          const double reach = P.radius[a] + P.radius[b] + skin_;
          if (dx * dx + dy * dy < reach * reach && !bonded(static_cast<std::uint32_t>(a), b)) scratch_.push_back(b);
        }
      }
    std::sort(scratch_.begin(), scratch_.end());
    for (auto b : scratch_) {
      table.i.push_back(static_cast<std::uint32_t>(a));
      table.j.push_back(b);
    }
  }
  table.finalize(n, rotations);
}

}  // namespace fracdem

namespace fracdem {

void BroadPhase::save(CheckpointWriter& out) const {
  out.put("builds", static_cast<std::uint64_t>(builds_));
  out.put("breaks_at_build", static_cast<std::uint64_t>(breaks_at_build_));
  out.put("x_at_build", x_at_build_);
  out.put("y_at_build", y_at_build_);
}

// The exclusions and the cell grid are rebuilt with the next list.
void BroadPhase::restore(const CheckpointReader& in, const World& w) {
  builds_ = in.scalar<std::uint64_t>("builds");
  breaks_at_build_ = in.scalar<std::uint64_t>("breaks_at_build");
  const long long n = builds_ ? static_cast<long long>(w.particles.n) : -1;
  in.get("x_at_build", x_at_build_, n);
  in.get("y_at_build", y_at_build_, n);
}

}  // namespace fracdem
