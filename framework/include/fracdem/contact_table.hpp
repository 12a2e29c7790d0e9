#pragma once
// Candidate contact pairs from the broad phase and the force slots a contact
// law fills for them. The table is rebuilt whenever the neighbour list is
// (Verlet skin exceeded, or a bond broke), always in the same (i, j) order, so
// the per-particle gather stays deterministic for any thread count.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fracdem {

struct ContactTable {
  // Pairs i < j within r_i + r_j + skin at the last rebuild, sorted by (i, j),
  // pairs joined by an intact bond excluded.
  std::vector<std::uint32_t> i, j;
  // Written by the contact law at every force evaluation.
  std::vector<double> overlap;         // > 0 while the pair touches
  std::vector<double> normal_force;    // repulsive > 0
  std::vector<double> fxi, fyi;        // force on i; j gets the opposite
  std::vector<double> ti, tj;          // moments on i and j (friction); empty without rotations
  // Gather lists as in BondTable: (pair << 1) | end.
  std::vector<std::uint32_t> adj_offset, adj;

  std::size_t size() const { return i.size(); }

  // Sizes the slots and builds the gather lists after the pairs changed.
  // Reuses capacity: after the first few rebuilds no allocation happens.
  void finalize(std::size_t particle_count, bool rotations) {
    const std::size_t m = size();
    for (auto* c : {&overlap, &normal_force, &fxi, &fyi}) c->assign(m, 0.0);
    if (rotations)
      for (auto* c : {&ti, &tj}) c->assign(m, 0.0);
    adj_offset.assign(particle_count + 1, 0);
    for (std::size_t c = 0; c < m; ++c) {
      ++adj_offset[i[c] + 1];
      ++adj_offset[j[c] + 1];
    }
    for (std::size_t p = 0; p < particle_count; ++p) adj_offset[p + 1] += adj_offset[p];
    adj.resize(2 * m);
    fill_.assign(adj_offset.begin(), adj_offset.end() - 1);
    for (std::size_t c = 0; c < m; ++c) {
      adj[fill_[i[c]]++] = static_cast<std::uint32_t>(c << 1);
      adj[fill_[j[c]]++] = static_cast<std::uint32_t>((c << 1) | 1u);
    }
  }

 private:
  std::vector<std::uint32_t> fill_;
};

}  // namespace fracdem
