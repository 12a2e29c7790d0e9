#pragma once
// Segmentation cracks of a transverse ply (PHYSICS.md §4.1, seed "Transverse Ply
// Cracking"): clusters of broken bulk bonds, found with union–find, and which of
// them span the ply thickness.
//
// Connectivity: two broken bonds belong to the same crack when they share an end
// node. On the triangular lattice consecutive cut bonds of a crack path are two
// sides of one triangle, so they always share a node; two cracks that meet at a
// node merge, which is what a branched or merging crack is. A cluster spans the
// ply when it holds a bond with an end in the bottom row of fibres and one with an
// end in the top row (the rows next to the interfaces): such a crack cuts the ply
// into segments. Its position is the mean x of its bond midpoints.
//
// Written for the analysis stage (once per load step), not for the step loop.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace fracdem::transverse_ply {

struct BrokenBond {
  std::uint32_t i, j;  // end nodes
  double xm;           // midpoint x
};

struct CrackCluster {
  std::vector<std::uint32_t> bonds;  // indices into the input, increasing
  bool touches_bottom = false, touches_top = false;
  double x = 0;  // mean midpoint x
  bool spanning() const { return touches_bottom && touches_top; }
};

// row_of(node): 0 for the bottom row, top_row for the top row, anything in between
// for the others. The clusters come out ordered by their smallest bond index, so
// the result does not depend on anything but the input order.
template <class RowOf>
std::vector<CrackCluster> crack_clusters(const std::vector<BrokenBond>& broken, std::uint32_t node_count,
                                         int top_row, RowOf&& row_of) {
  std::vector<std::uint32_t> parent(node_count);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];  // path halving
    return a;
  };
  for (const auto& b : broken) {
    const std::uint32_t ra = find(b.i), rb = find(b.j);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::vector<CrackCluster> out;
  std::vector<int> cluster_of_root(node_count, -1);
  for (std::uint32_t k = 0; k < broken.size(); ++k) {
    const auto& b = broken[k];
    const std::uint32_t r = find(b.i);
    if (cluster_of_root[r] < 0) {
      cluster_of_root[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    CrackCluster& c = out[static_cast<std::size_t>(cluster_of_root[r])];
    c.bonds.push_back(k);
    c.x += b.xm;
    for (std::uint32_t node : {b.i, b.j}) {
      const int row = row_of(node);
      if (row == 0) c.touches_bottom = true;
      if (row == top_row) c.touches_top = true;
    }
  }
  for (auto& c : out) c.x /= static_cast<double>(c.bonds.size());
  return out;
}

// Number of spanning cracks and the mean length of the segments they cut a ply
// of length `length` into (N cracks: N + 1 segments, ⟨L⟩ = length/(N + 1); the
// seed's segment length counts the pieces between cracks and the ply ends).
struct Segmentation {
  int cracks = 0;
  double mean_segment = 0;
};
inline Segmentation segmentation(const std::vector<CrackCluster>& clusters, double length) {
  Segmentation s;
  for (const auto& c : clusters) s.cracks += c.spanning();
  s.mean_segment = length / (s.cracks + 1);
  return s;
}

}  // namespace fracdem::transverse_ply
