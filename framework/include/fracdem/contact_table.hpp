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

  // Contact history: the elastic tangential displacement (static friction) of
  // each pair along t = (−n_y, n_x), allocated only when a law sets keep_slip in
  // its init(). It follows its pair across rebuilds of the list (matched by
  // (i, j)); a new pair starts at 0, a pair that stops touching is reset by the law.
  bool keep_slip = false;
  std::vector<double> slip;
  // Time advanced since the previous force evaluation: Δt inside a step, 0 for
  // an evaluation that does not advance time (the initial one, diagnostics), so
  // history only grows with the simulated motion.
  double dt = 0;

  std::size_t size() const { return i.size(); }

  // Called by the broad phase before it refills i and j: keeps the old pairs
  // and their history for finalize() to carry over.
  void begin_rebuild() {
    if (keep_slip) {
      prev_i_.swap(i);
      prev_j_.swap(j);
      prev_slip_.swap(slip);
    }
    i.clear();
    j.clear();
  }

  // Sizes the slots and builds the gather lists after the pairs changed.
  // Reuses capacity: after the first few rebuilds no allocation happens.
  void finalize(std::size_t particle_count, bool rotations) {
    const std::size_t m = size();
    for (auto* c : {&overlap, &normal_force, &fxi, &fyi}) c->assign(m, 0.0);
    if (rotations)
      for (auto* c : {&ti, &tj}) c->assign(m, 0.0);
    if (keep_slip) carry_slip();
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
  // Both lists are sorted by (i, j): one merge walk.
  void carry_slip() {
    const std::size_t m = size(), mp = prev_i_.size();
    slip.assign(m, 0.0);
    std::size_t q = 0;
    for (std::size_t c = 0; c < m && q < mp; ++c) {
      while (q < mp && (prev_i_[q] < i[c] || (prev_i_[q] == i[c] && prev_j_[q] < j[c]))) ++q;
      if (q < mp && prev_i_[q] == i[c] && prev_j_[q] == j[c] && q < prev_slip_.size()) slip[c] = prev_slip_[q];
    }
  }
  std::vector<std::uint32_t> fill_;
  std::vector<std::uint32_t> prev_i_, prev_j_;
  std::vector<double> prev_slip_;
};

}  // namespace fracdem
