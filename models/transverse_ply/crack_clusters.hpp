#pragma once
// Segmentation cracks of a transverse ply (docs/models/transverse_ply.md, Wittel et al.
// "Transverse Ply Cracking"): clusters of broken bulk bonds, found with union–find,
// and which of them span the ply thickness.
//
// Connectivity: two broken bonds belong to the same crack when they share an end
// node. On the triangular lattice consecutive cut bonds of a crack path are two
// sides of one triangle, so they always share a node; two cracks that meet at a
// node merge, which is what a branched or merging crack is. Hinges join more: a
// bond perpendicular to the load cannot bridge a transverse crack (its ends move
// apart along the load and it only tilts, carrying a force of third order in the
// opening), so two pieces of crack one lattice column apart, joined by such an
// intact bond, are one crack; the caller passes those bonds, and a hinge joins
// its two nodes when both are ends of broken bonds. A cluster spans the
// ply when it holds a bond with an end in the bottom row of fibres and one with an
// end in the top row (the rows next to the interfaces): such a crack cuts the ply
// into segments. Its position is the mean x of its bond midpoints.
//
// Written for the analysis stage (once per load step), not for the step loop.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace fracdem::transverse_ply {

struct BrokenBond {
  std::uint32_t i, j;         // end nodes
  double xm;                  // midpoint x
  std::uint64_t element = 0;  // element id (BondTable::id): a crack's identity, see CrackTracker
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
struct Hinge {
  std::uint32_t a, b;  // the end nodes of an intact bond perpendicular to the load
};
template <class RowOf>
std::vector<CrackCluster> crack_clusters(const std::vector<BrokenBond>& broken, std::uint32_t node_count,
                                         int top_row, RowOf&& row_of, const std::vector<Hinge>& hinges = {}) {
  std::vector<std::uint32_t> parent(node_count);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];  // path halving
    return a;
  };
  auto join = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ra = find(a), rb = find(b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  };
  for (const auto& b : broken) join(b.i, b.j);
  if (!hinges.empty()) {
    std::vector<std::uint8_t> on_crack(node_count, 0);
    for (const auto& b : broken) on_crack[b.i] = on_crack[b.j] = 1;
    for (const auto& h : hinges)
      if (on_crack[h.a] && on_crack[h.b]) join(h.a, h.b);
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
// of length `length` into (N cracks: N + 1 segments, ⟨L⟩ = length/(N + 1);
// Wittel et al.'s segment length counts the pieces between cracks and the ply ends).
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

// Segmentation cracks with an identity. A broken bond stays broken, so a crack
// once spanning spans for ever; but two spanning cracks can later join through
// broken bonds between them (a delamination inside the ply between two
// neighbours) and become one cluster. The tracker gives every new spanning
// cluster an anchor (the element id of its first broken bond) and counts cracks
// by anchors: a cluster that holds two anchors is two cracks, so N_seg never
// decreases and one crack is never counted twice. Call update() on every
// observation: two cracks that form and join between two calls count as one.
struct Crack {
  std::uint64_t anchor = 0;       // element id of one of its bonds
  double x = 0;                   // mean bond midpoint x when it first spanned
  double x_bottom = 0, x_top = 0;  // mean x of its nodes in the bottom and top fibre rows then
};

class CrackTracker {
 public:
  // Registers the spanning clusters that hold no known anchor; x_of(node) is the
  // node's x (reference position), row_of as for crack_clusters. Returns how
  // many cracks are new.
  template <class RowOf, class XOf>
  int update(const std::vector<BrokenBond>& broken, const std::vector<CrackCluster>& clusters, int top_row,
             RowOf&& row_of, XOf&& x_of) {
    int added = 0;
    for (const auto& c : clusters) {
      if (!c.spanning()) continue;
      bool known = false;
      for (auto k : c.bonds) known = known || std::binary_search(anchors_.begin(), anchors_.end(), broken[k].element);
      if (known) continue;
      Crack cr;
      cr.anchor = broken[c.bonds.front()].element;
      cr.x = c.x;
      // Mean x of its distinct nodes in the bottom and the top row.
      std::vector<std::uint32_t> ends;
      for (auto k : c.bonds)
        for (std::uint32_t node : {broken[k].i, broken[k].j})
          if (const int row = row_of(node); row == 0 || row == top_row) ends.push_back(node);
      std::sort(ends.begin(), ends.end());
      ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
      double sb = 0, st = 0;
      int nb = 0, nt = 0;
      for (auto node : ends) (row_of(node) == 0 ? (sb += x_of(node), ++nb) : (st += x_of(node), ++nt));
      cr.x_bottom = sb / nb;
      cr.x_top = st / nt;
      cracks_.push_back(cr);
      anchors_.insert(std::lower_bound(anchors_.begin(), anchors_.end(), cr.anchor), cr.anchor);
      ++added;
    }
    return added;
  }
  const std::vector<Crack>& cracks() const { return cracks_; }
  // The cracks found so far, as a checkpoint keeps them (anchors follow).
  void assign(std::vector<Crack> cracks) {
    cracks_ = std::move(cracks);
    anchors_.clear();
    for (const auto& c : cracks_) anchors_.push_back(c.anchor);
    std::sort(anchors_.begin(), anchors_.end());
  }

 private:
  std::vector<Crack> cracks_;           // in the order found
  std::vector<std::uint64_t> anchors_;  // sorted
};

// Micro-delamination at a crack root (Wittel et al. Fig. 8a): along one interface, the
// run of consecutive broken interface bonds that holds a broken bond within
// `reach` of the root x. Each interface bond stands for `pitch` of interface
// length (bonds sorted by midpoint x, `pitch` apart); d1 is the run's extent to
// the left of the root, d2 to the right, both 0 when no bond near the root broke.
struct InterfaceBond {
  double xm;
  bool broken;
};
struct Delamination {
  double d1 = 0, d2 = 0;
};
inline Delamination delamination(const std::vector<InterfaceBond>& row, double x_root, double reach, double pitch) {
  Delamination d;
  long lo = -1, hi = -1;
  for (long k = 0; k < static_cast<long>(row.size()); ++k)
    if (row[k].broken && std::abs(row[k].xm - x_root) <= reach) {
      if (lo < 0) lo = k;
      hi = k;
    }
  if (lo < 0) return d;
  while (lo > 0 && row[lo - 1].broken) --lo;
  while (hi + 1 < static_cast<long>(row.size()) && row[hi + 1].broken) ++hi;
  d.d1 = std::max(0.0, x_root - (row[lo].xm - 0.5 * pitch));
  d.d2 = std::max(0.0, (row[hi].xm + 0.5 * pitch) - x_root);
  return d;
}

}  // namespace fracdem::transverse_ply
