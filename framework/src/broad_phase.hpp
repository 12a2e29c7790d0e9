#pragma once
// Contact detection, broad phase: a uniform cell grid builds the list of pairs
// closer than r_i + r_j + skin (a Verlet list). The list is reused until some
// particle has moved more than half the skin since the last build, or a bond
// broke (the pair it joined becomes a contact candidate). Pairs joined by an
// intact bond are excluded. Pairs come out sorted by (i, j) whatever the
// thread count, so the contact gather is deterministic.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fracdem/checkpoint.hpp"
#include "fracdem/world.hpp"

namespace fracdem {

class BroadPhase {
 public:
  explicit BroadPhase(double skin) : skin_(skin) {}

  // Rebuilds the table if needed (or if `force`); returns true when it did.
  bool update(const World& w, ContactTable& table, bool rotations, bool force = false);
  // Builds unconditionally into `table` (tests compare this with brute force).
  void build(const World& w, ContactTable& table, bool rotations);

  double skin() const { return skin_; }
  std::size_t builds() const { return builds_; }
  // Checkpoint: when the list was last built decides when it is built next,
  // and so the order of the force sums after a restart.
  void save(CheckpointWriter& out) const;
  void restore(const CheckpointReader& in, const World& w);

 private:
  void build_exclusions(const World& w);
  bool bonded(std::uint32_t a, std::uint32_t b) const;

  double skin_;
  std::size_t builds_ = 0;
  std::size_t breaks_at_build_ = 0;
  std::vector<double> x_at_build_, y_at_build_;
  // Cell grid (counting sort of particles into cells).
  std::vector<std::uint32_t> cell_of_, cell_start_, cell_items_;
  // Intact bonded partners per particle, sorted: CSR.
  std::vector<std::uint32_t> excl_offset_, excl_;
  std::vector<std::uint32_t> scratch_;  // candidate partners of one particle
};

}  // namespace fracdem
