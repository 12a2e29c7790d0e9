#pragma once
// Deterministic per-particle sum of bond force slots (ARCHITECTURE.md): each
// particle adds its bonds' slots in increasing bond order, whatever the thread count.

#include "fracdem/bond_table.hpp"
#include "fracdem/contact_table.hpp"
#include "fracdem/state.hpp"
#include "fracdem/parallel.hpp"

namespace fracdem {

// Works for any table with the slot layout of BondTable (ContactTable too).
template <class Table>
inline void gather_slot_forces(const Table& t, ParticleState& p) {
  const std::uint32_t* off = t.adj_offset.data();
  const std::uint32_t* adj = t.adj.data();
  const double* fxi = t.fxi.data();
  const double* fyi = t.fyi.data();
  double* fx = p.fx.data();
  double* fy = p.fy.data();
  const long n = static_cast<long>(p.n);
  const bool torques = !t.ti.empty() && p.has_rotations;
  const double* ti = torques ? t.ti.data() : nullptr;
  const double* tj = torques ? t.tj.data() : nullptr;
  double* tq = torques ? p.torque.data() : nullptr;
  fracdem::parallel_for(n, [=](long q) {
    double sx = 0, sy = 0, st = 0;
    for (std::uint32_t k = off[q]; k < off[q + 1]; ++k) {
      const std::uint32_t e = adj[k];
      const std::uint32_t b = e >> 1;
      const double s = (e & 1u) ? -1.0 : 1.0;
      sx += s * fxi[b];
      sy += s * fyi[b];
      if (torques) st += (e & 1u) ? tj[b] : ti[b];
    }
    fx[q] += sx;
    fy[q] += sy;
    if (torques) tq[q] += st;
  });
}

inline void gather_bond_forces(const BondTable& t, ParticleState& p) { gather_slot_forces(t, p); }

}  // namespace fracdem
