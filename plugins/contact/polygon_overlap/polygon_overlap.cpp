// Contact of convex polygons by their overlap area (Wittel et al. Eqs. 5–6, docs/physics.md
// "Overlapping polygons").
// The overlap region P = P_i ∩ P_j (area A, centroid c) and the contact line
// through the two boundary intersection points come from fracdem/convex_overlap.hpp
// (CGAL exact predicates, inexact constructions). With n the line's normal from
// i to j, t = (−n_y, n_x), 1/L_c = (1/r_i + 1/r_j)/2 for the equivalent radii
// r = √(area/π) and m_eff = m_i m_j/(m_i + m_j):
//   F_n = E A / L_c − γ_n m_eff v_n        (≥ 0: contacts push, never pull)
//   F_t = −sign(v_t) min(γ_t m_eff |v_t|, μ F_n)
// or, with static friction (kt_ratio > 0, Cundall–Strack tangential spring):
//   ξ ← ξ + v_t Δt, |ξ| ≤ μ F_n / k_t,   F_t = clamp(−k_t ξ − γ_t m_eff v_t, ±μ F_n)
// with k_t = kt_ratio · E w / L_c, the normal stiffness dF_n/dδ = E w / L_c of a
// contact line of length w (w = √A without one). ξ is the pair's history
// (ContactTable::slip), reset when the pair separates. Wittel et al.'s law is the
// first form; the spring lets a pile come to rest instead of creeping, which
// matters here because the contact line of two polygons with straddling corners
// is tilted by δ/w, a small sideways push that viscous friction alone only slows.
// v_n, v_t are the components of the relative velocity of j with respect to i at
// c, rotations included: v_rel = (v_j + ω_j × (c − x_j)) − (v_i + ω_i × (c − x_i)).
// Wittel et al. write the normal force with the sign of the force on the other body
// and the damping as +γ_n m_eff v_n; docs/physics.md "Overlapping polygons" fixes
// the convention used here (v_n > 0 separating, the damping opposes it).
// The force F = F_n n + F_t t acts on j at c and −F on i at c, so each body gets
// the moment (c − x) × F and forces and moments about the origin sum to zero.
//
// Elastic energy (observation only): the normal force is not the gradient of a
// potential for general shapes. Reported is A² E / (2 L_c w), w = |P2 − P1|, the
// exact ∫F_n dδ for parallel flat faces (A = w δ); w = √A when the boundaries do
// not cross.
//
// Disks among polygons (docs/physics.md "Disks among polygons"): a particle with
// no vertices is a disk of its radius, and a pair with a disk gets the same law
// with the overlap region of circle ∩ polygon, or the lens of two circles
// (circle_overlap.hpp: exact area and centroid, the contact line through the
// boundary crossings); r_eq of a disk is its radius. A scene whose particles
// are all disks is refused: that is hertz_disk's case. Polygon-only scenes run
// the polygon loop alone (run<false>), as before disks existed.
//
// The law (F_n, damping, friction, the tangential spring and its slip clamp,
// L_c, r_eq, the energy) is fracdem/contact_law.hpp, shared with hertz_disk and
// the walls; this file has the geometry.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "circle_overlap.hpp"
#include "fracdem/contact_law.hpp"
#include "fracdem/convex_overlap.hpp"
#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/polygon.hpp"

namespace {

namespace contact = fracdem::contact;

class PolygonOverlap final : public fracdem::ContactLaw {
 public:
  explicit PolygonOverlap(const fracdem::Params& p)
      : E_(p.number("E")), gn_(p.number("gamma_n")), mu_(p.number("mu")), gt_(p.number("gamma_t")),
        kt_(p.number("kt_ratio")) {}

  static void describe(fracdem::Schema& s) {
    s.number("E").unit("Pa").positive().required().doc("elastic modulus of the overlap: F_n = E A / L_c");
    s.number("gamma_n").unit("1/s").non_negative().fallback(0.0).doc("normal damping rate: force −γ_n m_eff v_n");
    s.number("mu").unit("1").non_negative().fallback(0.0).doc("Coulomb friction coefficient");
    s.number("gamma_t").unit("1/s").non_negative().fallback(0.0).doc(
        "tangential damping rate: |F_t| = min(m_eff γ_t |v_t|, μ F_n)");
    s.number("kt_ratio").unit("1").non_negative().fallback(0.0).doc(
        "static friction: tangential spring k_t = kt_ratio × normal stiffness E w / L_c; 0: viscous friction only (seed)");
  }

  // Forces act at the overlap centroid, off the centre line: always moments.
  fracdem::Needs needs() const override { return {true}; }

  void init(fracdem::World& w) override {
    const auto& P = w.particles;
    if (!P.has_polygons)
      throw std::runtime_error("polygon_overlap needs polygon particles, but the model's particles are disks; "
                               "use hertz_disk, or a generator that makes polygons (random_polygons)");
    req_.resize(P.n);
    has_disks_ = false;
    std::vector<fracdem::Vec2> v;
    for (std::size_t p = 0; p < P.n; ++p) {
      const std::size_t nv = P.vertex_count(p);
      if (nv == 0) {  // a disk: r_eq = r
        if (!(P.radius[p] > 0))
          throw std::runtime_error("polygon_overlap: particle " + std::to_string(p) +
                                   " is a disk without a positive radius");
        req_[p] = P.radius[p];
        has_disks_ = true;
        continue;
      }
      if (nv < 3)
        throw std::runtime_error("polygon_overlap: particle " + std::to_string(p) + " has " + std::to_string(nv) +
                                 " vertices; a particle is a disk (none) or a polygon (at least 3)");
      if (nv > fracdem::kMaxPolygonVertices)
        throw std::runtime_error("polygon_overlap: particle " + std::to_string(p) + " has " + std::to_string(nv) +
                                 " vertices; at most " + std::to_string(fracdem::kMaxPolygonVertices) +
                                 " are supported");
      v.clear();
      for (std::size_t k = P.vertex_offset[p]; k < P.vertex_offset[p + 1]; ++k)
        v.push_back({P.vertex_x[k], P.vertex_y[k]});
      req_[p] = contact::equivalent_radius(fracdem::polygon_geometry(v.data(), v.size()).area);
    }
    wx_.resize(P.vertex_x.size());
    wy_.resize(P.vertex_y.size());
    if (mu_ > 0 && kt_ > 0) w.contacts.keep_slip = true;
  }

  void compute(const fracdem::ParticleState& P, fracdem::ContactTable& t) override {
    place_vertices(P);
    if (has_disks_) run<true>(P, t);
    else run<false>(P, t);
  }

  double energy(const fracdem::ParticleState& P, const fracdem::ContactTable& t) const override {
    place_vertices(P);
    return has_disks_ ? energy_of<true>(P, t) : energy_of<false>(P, t);
  }

 private:
  // Mixed: the scene has disks, and each pair looks at its particles' vertex
  // counts first; otherwise every pair is two polygons.
  template <bool Mixed>
  void run(const fracdem::ParticleState& P, fracdem::ContactTable& t) {
    const long m = static_cast<long>(t.size());
    const std::uint32_t *I = t.i.data(), *J = t.j.data();
    const std::uint32_t* off = P.vertex_offset.data();
    const double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data();
    const double *r = P.radius.data(), *mass = P.mass.data(), *req = req_.data();
    const double *wx = wx_.data(), *wy = wy_.data();
    const bool rot = P.has_rotations && !t.ti.empty();
    const double* om = rot ? P.omega.data() : nullptr;
    double *ov = t.overlap.data(), *fn = t.normal_force.data(), *fxi = t.fxi.data(), *fyi = t.fyi.data();
    double* ti = rot ? t.ti.data() : nullptr;
    double* tj = rot ? t.tj.data() : nullptr;
    const double E = E_, mu = mu_, kt = kt_;
    const bool spring = mu > 0 && kt > 0 && t.keep_slip;
    const contact::Law law{gn_, gt_, mu > 0 && (gt_ > 0 || spring), spring, t.dt};
    double* slip = spring ? t.slip.data() : nullptr;
    fracdem::parallel_for(m, [=](long c) {
      const std::uint32_t i = I[c], j = J[c];
      ov[c] = fn[c] = fxi[c] = fyi[c] = 0.0;
      if (rot) ti[c] = tj[c] = 0.0;
      double xi = spring ? slip[c] : 0.0;
      if (spring) slip[c] = 0.0;  // kept below only while the pair touches
      fracdem::ConvexOverlap o;
      if (!region<Mixed>(x, y, r, off, wx, wy, i, j, o)) return;
      const double lc = contact::overlap_length(req[i], req[j]);
      const double meff = contact::effective_mass(mass[i], mass[j]);
      // Relative velocity of j with respect to i at c.
      const contact::Velocity v =
          rot ? contact::relative_velocity(vx[i], vy[i], om[i], o.cx - x[i], o.cy - y[i], vx[j], vy[j], om[j],
                                           o.cx - x[j], o.cy - y[j])
              : contact::relative_velocity(vx[i], vy[i], vx[j], vy[j]);
      const contact::Response f = contact::respond(
          law, mu, contact::overlap_force(E, o.area, lc),
          [&] { return contact::overlap_tangential_stiffness(kt, E, contact::contact_width(o.line_length, o.area), lc); },
          meff, o.nx, o.ny, v.x, v.y, xi);
      if (spring) slip[c] = xi;
      ov[c] = o.area;
      fn[c] = f.normal;
      fxi[c] = -f.fx;  // j gets F at c, i the opposite
      fyi[c] = -f.fy;
      if (rot) {
        tj[c] = contact::moment(o.cx - x[j], o.cy - y[j], f.fx, f.fy);
        ti[c] = -contact::moment(o.cx - x[i], o.cy - y[i], f.fx, f.fy);
      }
    });
  }

  template <bool Mixed>
  double energy_of(const fracdem::ParticleState& P, const fracdem::ContactTable& t) const {
    const std::uint32_t* off = P.vertex_offset.data();
    // An overlap per pair, as costly as the force: a tenth of the HPFRCC tension
    // run was this loop serial. On the team, in parallel_add's fixed blocks.
    return fracdem::parallel_add(static_cast<long>(t.size()), [&](long c, double& e) {
      const std::uint32_t i = t.i[c], j = t.j[c];
      fracdem::ConvexOverlap o;
      if (!region<Mixed>(P.x.data(), P.y.data(), P.radius.data(), off, wx_.data(), wy_.data(), i, j, o)) return;
      const double lc = contact::overlap_length(req_[i], req_[j]);
      if constexpr (Mixed) {
        const bool disk_i = off[i + 1] == off[i], disk_j = off[j + 1] == off[j];
        if (disk_i && disk_j) {  // ∫ E A_lens / L_c dδ
          const double d = std::hypot(P.x[j] - P.x[i], P.y[j] - P.y[i]);
          e += E_ / lc * fracdem::circle_overlap::lens_depth_integral(P.radius[i], P.radius[j], d);
          return;
        }
        if ((disk_i || disk_j) && o.line_length > 0) {
          // The flat-face energy of the circular segment the contact line cuts
          // off: exact for a disk on a face, as E A² / (2 L_c w) is for faces.
          const std::uint32_t k = disk_i ? i : j;
          const double s = disk_i ? 1.0 : -1.0;  // n points from i to j: +n towards the polygon when i is the disk
          const double u = s * ((0.5 * (o.p1x + o.p2x) - P.x[k]) * o.nx + (0.5 * (o.p1y + o.p2y) - P.y[k]) * o.ny);
          const double rk = P.radius[k];
          e += E_ / lc * rk * rk * rk *
               fracdem::circle_overlap::segment_depth_integral(std::atan2(0.5 * o.line_length, u));
          return;
        }
      }
      e += contact::overlap_energy(E_, o.area, lc, contact::contact_width(o.line_length, o.area));
    });
  }

  // World vertices (x, y) + R(θ) v of every polygon, once per evaluation.
  void place_vertices(const fracdem::ParticleState& P) const {
    const std::uint32_t* off = P.vertex_offset.data();
    const double *x = P.x.data(), *y = P.y.data(), *th = P.has_rotations ? P.theta.data() : nullptr;
    const double *bx = P.vertex_x.data(), *by = P.vertex_y.data();
    double *wx = wx_.data(), *wy = wy_.data();
    fracdem::parallel_for(static_cast<long>(P.n), [=](long p) {
      const double c = th ? std::cos(th[p]) : 1.0, s = th ? std::sin(th[p]) : 0.0;
      for (std::uint32_t k = off[p]; k < off[p + 1]; ++k) {
        wx[k] = x[p] + c * bx[k] - s * by[k];
        wy[k] = y[p] + s * bx[k] + c * by[k];
      }
    });
  }

  // The overlap region of pair (i, j), its normal from i to j; false when the
  // interiors do not overlap.
  template <bool Mixed>
  static bool region(const double* x, const double* y, const double* r, const std::uint32_t* off, const double* wx,
                     const double* wy, std::uint32_t i, std::uint32_t j, fracdem::ConvexOverlap& o) {
    if constexpr (Mixed) {
      if (off[i + 1] == off[i] || off[j + 1] == off[j]) return disk_region(x, y, r, off, wx, wy, i, j, o);
    }
    return touching(x, y, r, off, wx, wy, i, j) &&
           fracdem::convex_overlap(wx + off[i], wy + off[i], off[i + 1] - off[i], wx + off[j], wy + off[j],
                                   off[j + 1] - off[j], x[i], y[i], x[j], y[j], o);
  }

  // Cheap rejections before the clipping: bounding circles, then the centre
  // line as a separating axis (the projections of the two polygons on it).
  static bool touching(const double* x, const double* y, const double* r, const std::uint32_t* off,
                       const double* wx, const double* wy, std::uint32_t i, std::uint32_t j) {
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double reach = r[i] + r[j];
    if (dx * dx + dy * dy >= reach * reach) return false;
    double hi = -HUGE_VAL, lo = HUGE_VAL;
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) hi = std::max(hi, (wx[k] - x[i]) * dx + (wy[k] - y[i]) * dy);
    for (std::uint32_t k = off[j]; k < off[j + 1]; ++k) lo = std::min(lo, (wx[k] - x[i]) * dx + (wy[k] - y[i]) * dy);
    return hi > lo;
  }

  // A pair with a disk: the bounding circles (exact for a disk), the centre
  // line as a separating axis (a disk projects to ± r |d| about its centre),
  // then the lens or the circle ∩ polygon region, and the normal from i to j.
  static bool disk_region(const double* x, const double* y, const double* r, const std::uint32_t* off,
                          const double* wx, const double* wy, std::uint32_t i, std::uint32_t j,
                          fracdem::ConvexOverlap& o) {
    namespace circle = fracdem::circle_overlap;
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d2 = dx * dx + dy * dy, reach = r[i] + r[j];
    if (d2 >= reach * reach) return false;
    const bool disk_i = off[i + 1] == off[i], disk_j = off[j + 1] == off[j];
    bool hit;
    if (disk_i && disk_j) {
      hit = circle::circle_circle(x[i], y[i], r[i], x[j], y[j], r[j], o);
    } else {
      double hi = disk_i ? r[i] * std::sqrt(d2) : -HUGE_VAL;
      double lo = disk_j ? d2 - r[j] * std::sqrt(d2) : HUGE_VAL;
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) hi = std::max(hi, (wx[k] - x[i]) * dx + (wy[k] - y[i]) * dy);
      for (std::uint32_t k = off[j]; k < off[j + 1]; ++k) lo = std::min(lo, (wx[k] - x[i]) * dx + (wy[k] - y[i]) * dy);
      if (!(hi > lo)) return false;
      const std::uint32_t d = disk_i ? i : j, p = disk_i ? j : i;
      hit = circle::circle_polygon(x[d], y[d], r[d], wx + off[p], wy + off[p], off[p + 1] - off[p], o);
    }
    if (hit) fracdem::orient_contact_normal(o, x[i], y[i], x[j], y[j]);
    return hit;
  }

  double E_, gn_, mu_, gt_, kt_;
  bool has_disks_ = false;
  std::vector<double> req_;
  mutable std::vector<double> wx_, wy_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::contact, "polygon_overlap", "1.0.0", PolygonOverlap,
               "contact of convex polygons (and of disks among them) by overlap area (CGAL clipping), damping and "
               "Coulomb friction, Wittel et al. Eqs. 5–6, docs/physics.md \"Overlapping polygons\"")
