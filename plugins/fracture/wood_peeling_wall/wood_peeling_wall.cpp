// Fracture of spruce wood in the RT plane: peeling and cell-wall fracture (Wittel et al.
// "Anisotropic Degradation of Wood", Fig. 13 and the text around it;
// docs/models/wood.md).
// The two mechanisms are independent; give p1, p2 or both.
//
// Cell-wall fracture (p2; seed: "a fracture criterion for tension failure and for
// bending failure with parameter p2 ..., where either equation needs to be fulfilled
// to delete the element stiffness"). Per beam of width w at unit thickness, with
// N = axial_force (positive in tension) and t_i, t_j the end moments:
//   tension  σ_t = N / w                       (area w · 1)
//   bending  σ_b = 6 max(|t_i|, |t_j|) / w²    (section modulus w²/6 of a unit-thickness wall)
// The beam breaks when σ_t ≥ p2 (cause wall_tension) or σ_b ≥ p2 (wall_bending); when
// both hold, the cause is the larger of σ_t/p2 and σ_b/p2 (tension on a tie).
// Compression never breaks (σ_t < 0). σ_b is only evaluated where the table has the
// rotational columns t_i/t_j, i.e. for beams: this law asks for no rotations itself
// (needs().rotations = false); a central-spring table is checked in tension only.
// w is the bond's own width from the generator (BondTable::width, the wood walls'
// density-dependent widths: "cell wall fracture depends strongly on the wall
// thickness"), otherwise the `width` parameter. p2 is drawn per bond, keyed on
// BondTable::id (docs/physics.md "Weibull thresholds"). Checked: every bond
// table, or the one of `wall_family`.
//
// Peeling (p1; seed: "Peeling is activated, when the force difference in opposite
// directions in a node exceeds a threshold, calculated from the critical stress p1
// and the affected area A. This mechanism only effects the beams oriented in
// tangential direction and p1 does not depend on the position inside the year ring").
// The bonds of the table of family `peel_family` (the wood generator's "tangential"
// walls) are the ones that peel; the pulls on the node come from every bond at it.
// Set-up from the reference positions (x0, y0), per particle with a peel-family bond:
//   T̂ = with one such bond, its direction from the node (the wood cell's tangential
//       wall, meeting the radial double wall at the node); with two, the unit chord
//       from the far end of one to the far end of the other (adjacency order); with
//       more, the pair whose reference directions are most opposite (smallest cosine,
//       the first such pair on a tie);
//   every bond k at the node, of any table, is on the + side if (far end − node)·T̂ > 0
//       and on the − side if < 0; a bond perpendicular to T̂ (|cos| < 1e-9) pulls on
//       neither side (the radial wall of a honeycomb V-node);
//   A  = mean width of the node's peel-family bonds (unit thickness: the section
//       through which the opposing pulls act; it follows the local wall width);
//   threshold p1 · A, p1 drawn per node keyed on the particle index (its own stream).
// Nodes without a bond on each side (a free end, a one-sided corner) never peel.
// At each check, with F_k the force bond k exerts on the node (fxi, fyi at end i,
// their opposite at end j; zero for a broken bond):
//   Δ = Σ_{+ side, intact} F_k·T̂ − Σ_{− side, intact} F_k·T̂,
// the difference of the forces pulling the node in opposite tangential directions:
// two sides pulling apart add their magnitudes (a tangential wall pulled off the
// radial walls it meets: Δ = 2 F_T); a node pushed one way by one side and pulled the
// same way by the other (its walls carrying a load through it) gives nearly nothing.
// Δ does not depend on the orientation chosen for T̂. The node peels when it still
// has an intact bond on each side and Δ ≥ p1 · A: all its intact peel-family bonds
// break with cause peeling.
//
// check(): walls and nodes are decided in parallel into per-bond and per-node flags,
// both from the forces of the current evaluation; then recorded serially, the wall
// breaks in table and bond order first, then the peeling nodes in node order (a bond
// both mechanisms took is recorded once, by the first). No allocation; the result
// does not depend on the thread count.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/random.hpp"

namespace {

using fracdem::BreakCause;
using fracdem::Distribution;
using fracdem::draw;

// Random streams, so p1 of node n and p2 of bond n are independent; claimed in
// init() (World::random_streams), which refuses a clash with another plugin.
constexpr std::uint64_t kStreamWall = 0x57414c4cULL;  // "WALL"
constexpr std::uint64_t kStreamPeel = 0x5045454cULL;  // "PEEL"

// "bonds[t] (family 'x')" or, for a block without family:, what it takes.
std::string table_name(const fracdem::BondTable& tab, std::size_t t) {
  return "bonds[" + std::to_string(t) + "] (" +
         (tab.family.empty() ? std::string("no family: every family of the model") : "family '" + tab.family + "'") +
         ")";
}

std::string families(const fracdem::World& w) {
  std::string s;
  for (const auto& tab : w.bonds) s += (s.empty() ? "" : ", ") + (tab.family.empty() ? "(all)" : tab.family);
  return s.empty() ? "(no bond tables)" : s;
}

class WoodPeelingWall final : public fracdem::FractureLaw {
 public:
  explicit WoodPeelingWall(const fracdem::Params& p)
      : peel_family_(p.string("peel_family")), where_(p.where()) {
    if (p.has("p1")) p1_ = p.distribution("p1"), has_p1_ = true;
    if (p.has("p2")) p2_ = p.distribution("p2"), has_p2_ = true;
    if (!has_p1_ && !has_p2_)
      throw std::runtime_error(where_ + ": give p1 (peeling strength, Pa), p2 (cell-wall strength, Pa) or both; "
                                        "with neither this law breaks nothing");
    if (p.has("wall_family")) wall_family_ = p.string("wall_family");
    if (p.has("width")) width_ = p.number("width");
  }

  static void describe(fracdem::Schema& s) {
    s.distribution("p1").unit("Pa").positive().doc(
        "peeling strength: a node breaks its peel_family bonds when the opposing tangential pulls of all its bonds differ by p1 × "
        "mean width of those bonds (Wittel et al. Fig. 13); per node, constant or Weibull; omit for no peeling (give p1, p2 "
        "or both)");
    s.distribution("p2").unit("Pa").positive().doc(
        "cell-wall strength: a bond breaks when N/w or 6 max(|t_i|, |t_j|)/w² reaches p2 (Wittel et al. Fig. 13); per bond, "
        "constant or Weibull; omit for no cell-wall fracture (give p1, p2 or both)");
    s.string("peel_family").fallback(std::string("tangential")).doc(
        "bond family that peels (the wood generator's tangential walls); needs its own bond block with this "
        "'family:'; used with p1");
    s.string("wall_family").doc("cell-wall fracture only in the bond block of this family; default: every bond table");
    s.number("width").unit("m").positive().doc(
        "wall width w for the bond tables the model gives no per-bond width (the model's widths win where it gives them)");
  }

  // Bending is checked only where the table has t_i/t_j (beams, which turn rotations on).
  fracdem::Needs needs() const override { return {}; }

  void init(fracdem::World& w) override {
    w.random_streams.claim_number(kStreamWall, "wood_peeling_wall/p2", "fracture/wood_peeling_wall");
    w.random_streams.claim_number(kStreamPeel, "wood_peeling_wall/p1", "fracture/wood_peeling_wall");
    // The wood mechanisms of Wittel et al. Fig. 13 (docs/physics.md "Wood fracture").
    peeling_ = w.break_causes.declare("peeling", {255, 127, 14}, "fracture/wood_peeling_wall");
    wall_tension_ = w.break_causes.declare("wall_tension", {44, 160, 44}, "fracture/wood_peeling_wall");
    wall_bending_ = w.break_causes.declare("wall_bending", {23, 190, 207}, "fracture/wood_peeling_wall");
    if (has_p2_) init_walls(w);
    if (has_p1_) init_peeling(w);
  }

  std::size_t check(fracdem::World& w) override {
    const std::size_t before = w.breaks.size();
    long wall_count = 0;
    for (std::size_t t = 0; t < walls_.size(); ++t) {
      auto& wt = walls_[t];
      if (!wt.active) continue;
      const auto& tab = w.bonds[t];
      const long m = static_cast<long>(tab.size());
      const double* axial = tab.axial_force.data();
      const std::uint8_t* broken = tab.broken.data();
      const double* width = wt.width.data();
      const double* p2 = wt.p2.data();
      std::uint8_t* flag = wt.flag.data();
      const auto tension = static_cast<std::uint8_t>(wall_tension_), bending = static_cast<std::uint8_t>(wall_bending_);
      long count;
      if (tab.ti.empty()) {
        count = fracdem::parallel_count(m, [=](long b) {
          const std::uint8_t f = (broken[b] == 0) & (axial[b] / width[b] >= p2[b]);
          flag[b] = f ? tension : 0;
          return static_cast<long>(f);
        });
      } else {
        const double* ti = tab.ti.data();
        const double* tj = tab.tj.data();
        count = fracdem::parallel_count(m, [=](long b) {
          const double wb = width[b];
          const double st = axial[b] / wb;
          const double sb = 6.0 * std::fmax(std::fabs(ti[b]), std::fabs(tj[b])) / (wb * wb);
          std::uint8_t f = 0;
          // Same p2 for both: the larger ratio is the larger stress; tension on a tie.
          if (broken[b] == 0 && (st >= p2[b] || sb >= p2[b]))
            f = sb > st ? bending : tension;
          flag[b] = f;
          return static_cast<long>(f != 0);
        });
      }
      wt.any = count > 0;
      wall_count += count;
    }

    long peel_count = 0;
    const long nn = static_cast<long>(node_.size());
    if (nn > 0) {
      for (std::size_t t = 0; t < w.bonds.size(); ++t)  // the tables' columns, no allocation
        fx_[t] = w.bonds[t].fxi.data(), fy_[t] = w.bonds[t].fyi.data(), broken_[t] = w.bonds[t].broken.data();
      const double* const* fx = fx_.data();
      const double* const* fy = fy_.data();
      const std::uint8_t* const* broken = broken_.data();
      const std::uint32_t* et = entry_table_.data();
      const std::uint32_t* off = node_offset_.data();
      const std::uint32_t* eb = entry_bond_.data();
      const double* ec = entry_coef_.data();
      const std::int8_t* es = entry_side_.data();
      const double* tx = tx_.data();
      const double* ty = ty_.data();
      const double* thr = threshold_.data();
      std::uint8_t* flag = node_flag_.data();
      peel_count = fracdem::parallel_count(nn, [=](long n) {
        double delta = 0;
        bool plus = false, minus = false;
        for (std::uint32_t e = off[n]; e < off[n + 1]; ++e) {
          const std::uint32_t b = eb[e], t = et[e];
          if (broken[t][b]) continue;
          // ec = side (±1) × end sign (+1 at end i, −1 at end j): side × F_k·T̂.
          delta += ec[e] * (fx[t][b] * tx[n] + fy[t][b] * ty[n]);
          plus |= es[e] > 0;
          minus |= es[e] < 0;
        }
        const std::uint8_t f = plus & minus & (delta >= thr[n]);
        flag[n] = f;
        return static_cast<long>(f);
      });
    }

    if (wall_count == 0 && peel_count == 0) return 0;
    for (std::size_t t = 0; t < walls_.size(); ++t) {
      const auto& wt = walls_[t];
      if (!wt.active || !wt.any) continue;
      for (std::size_t b = 0; b < wt.flag.size(); ++b)
        if (wt.flag[b])
          w.break_bond(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(b),
                       static_cast<BreakCause>(wt.flag[b]));
    }
    if (peel_count > 0)
      for (std::size_t n = 0; n < node_.size(); ++n) {
        if (!node_flag_[n]) continue;
        for (std::uint32_t e = peel_offset_[n]; e < peel_offset_[n + 1]; ++e)
          w.break_bond(peel_table_, peel_bond_[e], peeling_);  // skips bonds already broken
      }
    return w.breaks.size() - before;
  }

 private:
  void init_walls(fracdem::World& w) {
    walls_.assign(w.bonds.size(), {});
    std::size_t taken = 0;
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      const auto& tab = w.bonds[t];
      if (!wall_family_.empty() && tab.family != wall_family_) continue;
      ++taken;
      const bool own = !tab.width.empty();
      if (!own && !(width_ > 0))
        throw std::runtime_error(where_ + ".width: the model gives the bonds of " + table_name(tab, t) +
                                 " no width, and the cell-wall stresses N/w and 6M/w² need one: give width (m) "
                                 "in this block, or restrict the cell-wall check with wall_family");
      auto& wt = walls_[t];
      wt.active = true;
      const std::size_t m = tab.size();
      wt.width = own ? tab.width : std::vector<double>(m, width_);
      wt.p2.resize(m);
      wt.flag.assign(m, 0);
      for (std::size_t b = 0; b < m; ++b) wt.p2[b] = draw(p2_, w.seed, tab.id[b], kStreamWall);
    }
    if (!wall_family_.empty() && taken == 0)
      throw std::runtime_error(where_ + ".wall_family: no bond block takes family '" + wall_family_ +
                               "'; the bond tables' families are: " + families(w));
  }

  void init_peeling(fracdem::World& w) {
    std::size_t t = 0;
    while (t < w.bonds.size() && w.bonds[t].family != peel_family_) ++t;
    if (t == w.bonds.size())
      throw std::runtime_error(where_ + ".peel_family: no bond block takes family '" + peel_family_ +
                               "'; the bond tables' families are: " + families(w) +
                               " (peeling needs the tangential walls in a bond block of their own, with 'family: " +
                               peel_family_ + "')");
    peel_table_ = static_cast<std::uint32_t>(t);
    const auto& tab = w.bonds[t];
    const bool own = !tab.width.empty();
    if (!own && !(width_ > 0))
      throw std::runtime_error(where_ + ".width: the model gives the bonds of " + table_name(tab, t) +
                               " no width, and the peeling area A (their mean width) needs one: give width (m) in "
                               "this block");
    const auto& P = w.particles;
    node_offset_.assign(1, 0);
    peel_offset_.assign(1, 0);
    fx_.assign(w.bonds.size(), nullptr);
    fy_.assign(w.bonds.size(), nullptr);
    broken_.assign(w.bonds.size(), nullptr);
    std::vector<std::uint32_t> bonds;
    std::vector<double> dx, dy;
    auto far_end = [](const fracdem::BondTable& T, std::uint32_t a) {
      const std::uint32_t b = T.adj[a] >> 1;
      return (T.adj[a] & 1u) ? T.i[b] : T.j[b];
    };
    for (std::uint32_t p = 0; p < P.n; ++p) {
      const std::uint32_t a0 = tab.adj_offset[p], a1 = tab.adj_offset[p + 1];
      if (a1 == a0) continue;
      bonds.clear(), dx.clear(), dy.clear();
      double wsum = 0;
      for (std::uint32_t a = a0; a < a1; ++a) {
        const std::uint32_t b = tab.adj[a] >> 1, far = far_end(tab, a);
        bonds.push_back(b);
        dx.push_back(P.x0[far] - P.x0[p]);
        dy.push_back(P.y0[far] - P.y0[p]);
        wsum += own ? tab.width[b] : width_;
      }
      double tx = dx[0], ty = dy[0];  // one peel-family bond: its own direction
      if (bonds.size() >= 2) {
        // The pair of bonds whose reference directions are most opposite.
        std::size_t ka = 0, kb = 1;
        double best = 2;
        for (std::size_t u = 0; u < bonds.size(); ++u)
          for (std::size_t v = u + 1; v < bonds.size(); ++v) {
            const double c = (dx[u] * dx[v] + dy[u] * dy[v]) / (std::hypot(dx[u], dy[u]) * std::hypot(dx[v], dy[v]));
            if (c < best) best = c, ka = u, kb = v;
          }
        tx = dx[kb] - dx[ka], ty = dy[kb] - dy[ka];  // far end a → far end b
      }
      const double len = std::hypot(tx, ty);
      if (!(len > 0)) continue;  // coinciding far ends: no tangential direction
      tx /= len, ty /= len;
      // Every bond at the node, of every table, on its side of T̂.
      const std::size_t first = entry_bond_.size();
      bool plus = false, minus = false;
      for (std::size_t t = 0; t < w.bonds.size(); ++t) {
        const auto& T = w.bonds[t];
        for (std::uint32_t a = T.adj_offset[p]; a < T.adj_offset[p + 1]; ++a) {
          const std::uint32_t far = far_end(T, a);
          const double ex = P.x0[far] - P.x0[p], ey = P.y0[far] - P.y0[p];
          const double c = (ex * tx + ey * ty) / std::hypot(ex, ey);
          if (std::fabs(c) < 1e-9) continue;
          const std::int8_t side = c > 0 ? 1 : -1;
          (side > 0 ? plus : minus) = true;
          entry_table_.push_back(static_cast<std::uint32_t>(t));
          entry_bond_.push_back(T.adj[a] >> 1);
          entry_side_.push_back(side);
          entry_coef_.push_back(side * ((T.adj[a] & 1u) ? -1.0 : 1.0));  // the force on j is −(fxi, fyi)
        }
      }
      if (!plus || !minus) {
        entry_table_.resize(first), entry_bond_.resize(first), entry_side_.resize(first), entry_coef_.resize(first);
        continue;
      }
      node_offset_.push_back(static_cast<std::uint32_t>(entry_bond_.size()));
      for (auto b : bonds) peel_bond_.push_back(b);
      peel_offset_.push_back(static_cast<std::uint32_t>(peel_bond_.size()));
      node_.push_back(p);
      tx_.push_back(tx);
      ty_.push_back(ty);
      const double area = wsum / static_cast<double>(bonds.size());
      threshold_.push_back(draw(p1_, w.seed, p, kStreamPeel) * area);
    }
    node_flag_.assign(node_.size(), 0);
  }

  struct WallTable {
    bool active = false;  // this law checks the table
    bool any = false;     // some flag set by the last check
    std::vector<double> width, p2;
    std::vector<std::uint8_t> flag;  // BreakCause code of this check, 0: holds
  };

  Distribution p1_, p2_;
  bool has_p1_ = false, has_p2_ = false;
  std::string peel_family_, wall_family_, where_;
  double width_ = 0;  // 0: not given
  // The causes this law declared (init); their codes are the historic 5, 6, 7.
  BreakCause peeling_ = BreakCause::Peeling, wall_tension_ = BreakCause::WallTension,
             wall_bending_ = BreakCause::WallBending;
  std::vector<WallTable> walls_;

  // Peeling nodes, flat: node n is particle node_[n]; the bonds pulling on it (every
  // table) are entries node_offset_[n] .. node_offset_[n + 1] of entry_*, the ones that
  // peel off peel_bond_[peel_offset_[n] .. peel_offset_[n + 1]) of peel_table_.
  std::uint32_t peel_table_ = 0;
  std::vector<std::uint32_t> node_, node_offset_, entry_table_, entry_bond_, peel_offset_, peel_bond_;
  std::vector<const double*> fx_, fy_;
  std::vector<const std::uint8_t*> broken_;
  std::vector<std::int8_t> entry_side_;  // +1 / −1
  std::vector<double> entry_coef_;       // side × end sign
  std::vector<double> tx_, ty_, threshold_;  // T̂ and p1 · A per node
  std::vector<std::uint8_t> node_flag_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::fracture, "wood_peeling_wall", "1.0.0", WoodPeelingWall,
               "wood fracture: peeling of tangential walls at a node (p1) and cell-wall tension/bending (p2), Wittel et al. "
               "Fig. 13, docs/models/wood.md")
