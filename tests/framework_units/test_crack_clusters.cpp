// Segmentation-crack detection of the transverse ply model (issue 6,
// models/transverse_ply/crack_clusters.hpp) on hand-made broken-bond patterns
// of a triangular lattice of 4 rows × 10 columns (node = row · 10 + column): a
// crack spanning the ply, one that stops short, a branched one, two cracks
// merging, two separate ones; the result does not depend on the input order.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "transverse_ply/crack_clusters.hpp"

namespace {

using fracdem::transverse_ply::BrokenBond;
using fracdem::transverse_ply::crack_clusters;
using fracdem::transverse_ply::segmentation;

constexpr int kNx = 10, kRows = 4;
std::uint32_t node(int row, int col) { return static_cast<std::uint32_t>(row * kNx + col); }

std::vector<BrokenBond> bonds(const std::vector<std::pair<std::pair<int, int>, std::pair<int, int>>>& list) {
  std::vector<BrokenBond> out;
  for (const auto& [a, b] : list)
    out.push_back({node(a.first, a.second), node(b.first, b.second), 0.5 * (a.second + b.second)});
  return out;
}

// A crack between columns c and c + 1 from row 0 up to row `top`: the horizontal
// bond of each row and the diagonal joining the rows across the crack.
std::vector<std::pair<std::pair<int, int>, std::pair<int, int>>> vertical(int c, int top) {
  std::vector<std::pair<std::pair<int, int>, std::pair<int, int>>> v;
  for (int r = 0; r <= top; ++r) {
    v.push_back({{r, c}, {r, c + 1}});
    if (r < top) v.push_back({{r, c + 1}, {r + 1, c}});
  }
  return v;
}

auto row_of = [](std::uint32_t n) { return static_cast<int>(n) / kNx; };

std::vector<fracdem::transverse_ply::CrackCluster> find(const std::vector<BrokenBond>& b) {
  return crack_clusters(b, kNx * kRows, kRows - 1, row_of);
}

}  // namespace

TEST(CrackClusters, ACrackThroughTheThicknessSpans) {
  const auto c = find(bonds(vertical(4, 3)));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].spanning());
  EXPECT_EQ(c[0].bonds.size(), 7u);
  EXPECT_NEAR(c[0].x, (4 * 4.5 + 3 * 4.5) / 7, 1e-12);
  const auto s = segmentation(c, 10.0);
  EXPECT_EQ(s.cracks, 1);
  EXPECT_DOUBLE_EQ(s.mean_segment, 5.0);
}

TEST(CrackClusters, ACrackThatStopsShortDoesNotSpan) {
  const auto c = find(bonds(vertical(4, 2)));  // rows 0 to 2 of 0 to 3
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].touches_bottom);
  EXPECT_FALSE(c[0].touches_top);
  EXPECT_EQ(segmentation(c, 10.0).cracks, 0);
  // Nothing broken: no crack, one segment.
  EXPECT_TRUE(find({}).empty());
  EXPECT_DOUBLE_EQ(segmentation(find({}), 10.0).mean_segment, 10.0);
}

TEST(CrackClusters, ABranchedCrackIsOneCrack) {
  auto v = vertical(4, 3);
  v.push_back({{2, 5}, {2, 6}});  // a branch leaving the crack sideways at row 2
  v.push_back({{2, 6}, {1, 7}});
  const auto c = find(bonds(v));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].spanning());
  EXPECT_EQ(segmentation(c, 10.0).cracks, 1);
}

TEST(CrackClusters, TwoCracksMergingCountOnceAndTwoSeparateCountTwice) {
  // Two cracks from the bottom at columns 1 and 6, up to row 2, joined along row 3.
  auto v = vertical(1, 2);
  const auto w = vertical(6, 2);
  v.insert(v.end(), w.begin(), w.end());
  v.push_back({{2, 2}, {3, 1}});  // each climbs into row 3 ...
  v.push_back({{2, 7}, {3, 6}});
  for (int col = 1; col < 6; ++col) v.push_back({{3, col}, {3, col + 1}});  // ... where they meet
  const auto merged = find(bonds(v));
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(segmentation(merged, 10.0).cracks, 1);
  // Two separate spanning cracks: three segments.
  auto two = vertical(1, 3);
  const auto other = vertical(6, 3);
  two.insert(two.end(), other.begin(), other.end());
  const auto c = find(bonds(two));
  ASSERT_EQ(c.size(), 2u);
  const auto s = segmentation(c, 9.0);
  EXPECT_EQ(s.cracks, 2);
  EXPECT_DOUBLE_EQ(s.mean_segment, 3.0);
  EXPECT_LT(c[0].x, c[1].x);  // ordered by their first bond
}

TEST(CrackClusters, TheInputOrderDoesNotChangeTheCracks) {
  auto v = vertical(1, 3);
  const auto w = vertical(6, 2);
  v.insert(v.end(), w.begin(), w.end());
  auto b = bonds(v);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::shuffle(b.begin(), b.end(), rng);
    const auto c = find(b);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(segmentation(c, 10.0).cracks, 1);
    std::size_t total = 0;
    for (const auto& k : c) total += k.bonds.size();
    EXPECT_EQ(total, b.size());
  }
}

// Two pieces of crack one column apart, rows 0-1 between columns 4 and 5 and
// rows 2-3 between columns 5 and 6: no broken bond joins them, but the intact
// bond (1,5)-(2,5) across the load cannot bridge the opening (a hinge).
std::vector<std::pair<std::pair<int, int>, std::pair<int, int>>> offset_pieces() {
  auto v = vertical(4, 1);
  v.push_back({{2, 5}, {2, 6}});
  v.push_back({{2, 6}, {3, 5}});
  v.push_back({{3, 5}, {3, 6}});
  return v;
}

TEST(CrackClusters, AHingeBondJoinsCrackPiecesOneColumnApart) {
  using fracdem::transverse_ply::Hinge;
  const auto b = bonds(offset_pieces());
  const auto apart = find(b);
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_EQ(segmentation(apart, 10.0).cracks, 0);
  const std::vector<Hinge> hinge = {{node(1, 5), node(2, 5)}};
  const auto joined = crack_clusters(b, kNx * kRows, kRows - 1, row_of, hinge);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_TRUE(joined[0].spanning());
  // A hinge with an end off the crack joins nothing.
  const std::vector<Hinge> off = {{node(1, 5), node(2, 9)}, {node(0, 0), node(1, 0)}};
  EXPECT_EQ(crack_clusters(b, kNx * kRows, kRows - 1, row_of, off).size(), 2u);
}

TEST(CrackTracker, CracksKeepTheirIdentityWhenTheyJoin) {
  using fracdem::transverse_ply::CrackTracker;
  auto with_ids = [](std::vector<BrokenBond> b) {
    for (std::size_t k = 0; k < b.size(); ++k)  // element id from the end nodes: the same bond, the same id
      b[k].element = std::min(b[k].i, b[k].j) * 1000u + std::max(b[k].i, b[k].j);
    return b;
  };
  auto x_of = [](std::uint32_t n) { return static_cast<double>(n % kNx); };
  CrackTracker tr;
  auto v = vertical(1, 3);
  auto b = with_ids(bonds(v));
  EXPECT_EQ(tr.update(b, find(b), kRows - 1, row_of, x_of), 1);
  EXPECT_EQ(tr.update(b, find(b), kRows - 1, row_of, x_of), 0) << "the same state adds nothing";
  EXPECT_DOUBLE_EQ(tr.cracks()[0].x_bottom, 1.5);  // nodes (0,1) and (0,2)
  EXPECT_DOUBLE_EQ(tr.cracks()[0].x_top, 1.5);
  const auto w = vertical(6, 3);
  v.insert(v.end(), w.begin(), w.end());
  b = with_ids(bonds(v));
  EXPECT_EQ(tr.update(b, find(b), kRows - 1, row_of, x_of), 1);
  ASSERT_EQ(tr.cracks().size(), 2u);
  // A delamination inside the ply joins them along row 2: one cluster, still two cracks.
  for (int col = 2; col < 6; ++col) v.push_back({{2, col}, {2, col + 1}});
  b = with_ids(bonds(v));
  const auto c = find(b);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(tr.update(b, c, kRows - 1, row_of, x_of), 0);
  EXPECT_EQ(tr.cracks().size(), 2u);
}

TEST(Delamination, RunOfBrokenInterfaceBondsAroundTheCrackRoot) {
  using fracdem::transverse_ply::delamination;
  using fracdem::transverse_ply::InterfaceBond;
  // Interface bonds every 0.5, broken from x = 1.5 to 3.0: the root at x = 2
  // sees 0.75 to the left (to 1.5 − 0.25) and 1.25 to the right (to 3.0 + 0.25).
  std::vector<InterfaceBond> row;
  for (int k = 0; k < 20; ++k) row.push_back({0.5 * k, k >= 3 && k <= 6});
  auto d = delamination(row, 2.0, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(d.d1, 0.75);
  EXPECT_DOUBLE_EQ(d.d2, 1.25);
  // A root whose neighbourhood holds: no delamination, however close the run.
  d = delamination(row, 5.0, 1.0, 0.5);
  EXPECT_EQ(d.d1, 0.0);
  EXPECT_EQ(d.d2, 0.0);
  // A gap ends the run.
  row[5].broken = false;
  d = delamination(row, 1.5, 0.2, 0.5);
  EXPECT_DOUBLE_EQ(d.d1, 0.25);
  EXPECT_DOUBLE_EQ(d.d2, 0.75);  // bonds 3 and 4: to 2.0 + 0.25
}
