// Contact of convex polygons by their overlap area (seed Eqs. 5–6, PHYSICS.md §2.2).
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
// (ContactTable::slip), reset when the pair separates. The seed's law is the
// first form; the spring lets a pile come to rest instead of creeping, which
// matters here because the contact line of two polygons with straddling corners
// is tilted by δ/w, a small sideways push that viscous friction alone only slows.
// v_n, v_t are the components of the relative velocity of j with respect to i at
// c, rotations included: v_rel = (v_j + ω_j × (c − x_j)) − (v_i + ω_i × (c − x_i)).
// The seed writes the normal force with the sign of the force on the other body
// and the damping as +γ_n m_eff v_n; PHYSICS.md §2.2 fixes the convention used here
// (v_n > 0 separating, the damping opposes it).
// The force F = F_n n + F_t t acts on j at c and −F on i at c, so each body gets
// the moment (c − x) × F and forces and moments about the origin sum to zero.
//
// Elastic energy (observation only): the normal force is not the gradient of a
// potential for general shapes. Reported is A² E / (2 L_c w), w = |P2 − P1|, the
// exact ∫F_n dδ for parallel flat faces (A = w δ); w = √A when the boundaries do
// not cross.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/convex_overlap.hpp"
#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"
#include "fracdem/polygon.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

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
    std::vector<fracdem::Vec2> v;
    for (std::size_t p = 0; p < P.n; ++p) {
      const std::size_t nv = P.vertex_count(p);
      if (nv < 3)
        throw std::runtime_error("polygon_overlap: particle " + std::to_string(p) +
                                 " is a disk; every particle of a polygon_overlap scene must be a polygon");
      if (nv > fracdem::kMaxPolygonVertices)
        throw std::runtime_error("polygon_overlap: particle " + std::to_string(p) + " has " + std::to_string(nv) +
                                 " vertices; at most " + std::to_string(fracdem::kMaxPolygonVertices) +
                                 " are supported");
      v.clear();
      for (std::size_t k = P.vertex_offset[p]; k < P.vertex_offset[p + 1]; ++k)
        v.push_back({P.vertex_x[k], P.vertex_y[k]});
      req_[p] = std::sqrt(fracdem::polygon_geometry(v.data(), v.size()).area / kPi);
    }
    wx_.resize(P.vertex_x.size());
    wy_.resize(P.vertex_y.size());
    if (mu_ > 0 && kt_ > 0) w.contacts.keep_slip = true;
  }

  void compute(const fracdem::ParticleState& P, fracdem::ContactTable& t) override {
    place_vertices(P);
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
    const double E = E_, gn = gn_, mu = mu_, gt = gt_, kt = kt_, dt = t.dt;
    const bool spring = mu > 0 && kt > 0 && t.keep_slip;
    const bool friction = mu > 0 && (gt > 0 || spring);
    double* slip = spring ? t.slip.data() : nullptr;
    fracdem::parallel_for(m, [=](long c) {
      const std::uint32_t i = I[c], j = J[c];
      ov[c] = fn[c] = fxi[c] = fyi[c] = 0.0;
      if (rot) ti[c] = tj[c] = 0.0;
      const double xi_old = spring ? slip[c] : 0.0;
      if (spring) slip[c] = 0.0;  // kept below only while the pair touches
      fracdem::ConvexOverlap o;
      if (!touching(x, y, r, off, wx, wy, i, j) ||
          !fracdem::convex_overlap(wx + off[i], wy + off[i], off[i + 1] - off[i], wx + off[j], wy + off[j],
                                   off[j + 1] - off[j], x[i], y[i], x[j], y[j], o))
        return;
      const double lc = 2.0 * req[i] * req[j] / (req[i] + req[j]);
      const double meff = mass[i] * mass[j] / (mass[i] + mass[j]);
      // Relative velocity of j with respect to i at c (ω × a = (−ω a_y, ω a_x)).
      double vrx = vx[j] - vx[i], vry = vy[j] - vy[i];
      if (rot) {
        vrx += -om[j] * (o.cy - y[j]) + om[i] * (o.cy - y[i]);
        vry += om[j] * (o.cx - x[j]) - om[i] * (o.cx - x[i]);
      }
      const double nx = o.nx, ny = o.ny;
      const double vn = vrx * nx + vry * ny;  // > 0 separating
      const double f = std::max(E * o.area / lc - gn * meff * vn, 0.0);
      double ft = 0.0;  // along t = (−n_y, n_x)
      if (friction) {
        const double vt = -vrx * ny + vry * nx, cap = mu * f;
        double spring_force = 0.0;
        if (spring) {
          const double w = o.line_length > 0 ? o.line_length : std::sqrt(o.area);
          const double k = kt * E * w / lc;
          double xi = xi_old + vt * dt;
          if (k * std::fabs(xi) > cap) xi = std::copysign(cap / k, xi);  // sliding: the spring holds the limit
          slip[c] = xi;
          spring_force = -k * xi;
        }
        ft = std::clamp(spring_force - meff * gt * vt, -cap, cap);
      }
      const double fjx = f * nx - ft * ny, fjy = f * ny + ft * nx;  // on j, at c
      ov[c] = o.area;
      fn[c] = f;
      fxi[c] = -fjx;
      fyi[c] = -fjy;
      if (rot) {
        tj[c] = (o.cx - x[j]) * fjy - (o.cy - y[j]) * fjx;
        ti[c] = -((o.cx - x[i]) * fjy - (o.cy - y[i]) * fjx);
      }
    });
  }

  double energy(const fracdem::ParticleState& P, const fracdem::ContactTable& t) const override {
    place_vertices(P);
    const std::uint32_t* off = P.vertex_offset.data();
    // An overlap per pair, as costly as the force: a tenth of the HPFRCC tension
    // run was this loop serial. On the team, in parallel_add's fixed blocks.
    return fracdem::parallel_add(static_cast<long>(t.size()), [&](long c, double& e) {
      const std::uint32_t i = t.i[c], j = t.j[c];
      fracdem::ConvexOverlap o;
      if (!touching(P.x.data(), P.y.data(), P.radius.data(), off, wx_.data(), wy_.data(), i, j) ||
          !fracdem::convex_overlap(wx_.data() + off[i], wy_.data() + off[i], off[i + 1] - off[i],
                                   wx_.data() + off[j], wy_.data() + off[j], off[j + 1] - off[j], P.x[i], P.y[i],
                                   P.x[j], P.y[j], o))
        return;
      const double lc = 2.0 * req_[i] * req_[j] / (req_[i] + req_[j]);
      const double w = o.line_length > 0 ? o.line_length : std::sqrt(o.area);
      e += E_ * o.area * o.area / (2.0 * lc * w);
    });
  }

 private:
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

  double E_, gn_, mu_, gt_, kt_;
  std::vector<double> req_;
  mutable std::vector<double> wx_, wy_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::contact, "polygon_overlap", "1.0.0", PolygonOverlap,
               "contact of convex polygons by overlap area (CGAL clipping), damping and Coulomb friction, "
               "seed Eqs. 5–6, PHYSICS.md §2.2")
