// Hertz contact of disks (seed Eq. 4, PHYSICS.md §2.1).
// Overlap δ = r_i + r_j − l > 0, 1/R* = 1/r_i + 1/r_j, 1/E* = 2 (1 − ν²)/E (one
// material for all particles), normal force F_n = (4/3) E* √R* δ^(3/2), repulsive
// (the seed prints 3/4 and the opposite overlap sign; PHYSICS.md corrects both).
// Optional viscous normal damping −γ_n m_eff v_n (the total normal force is kept
// ≥ 0: contacts do not pull), and Coulomb friction with tangential damping,
// |F_t| = min(m_eff γ_t |v_t|, μ F_n) against the tangential sliding velocity at
// the contact point (rotations included). Friction gives moments, so the law
// asks for rotational degrees of freedom only when μ γ_t > 0.

#include <algorithm>
#include <cmath>
#include <vector>

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"

namespace {

class HertzDisk final : public fracdem::ContactLaw {
 public:
  explicit HertzDisk(const fracdem::Params& p)
      : E_(p.number("E")), nu_(p.number("nu")), gn_(p.number("gamma_n")), mu_(p.number("mu")),
        gt_(p.number("gamma_t")) {
    estar_ = E_ / (2.0 * (1.0 - nu_ * nu_));
  }

  static void describe(fracdem::Schema& s) {
    s.number("E").unit("Pa").positive().required().doc("Young's modulus of the particles");
    s.number("nu").unit("1").min(-1, true).max(0.5).required().doc("Poisson ratio of the particles");
    s.number("gamma_n").unit("1/s").non_negative().fallback(0.0).doc("normal damping rate: force −γ_n m_eff v_n");
    s.number("mu").unit("1").non_negative().fallback(0.0).doc("Coulomb friction coefficient");
    s.number("gamma_t").unit("1/s").non_negative().fallback(0.0).doc(
        "tangential damping rate: |F_t| = min(m_eff γ_t |v_t|, μ F_n)");
  }

  fracdem::Needs needs() const override { return {mu_ > 0 && gt_ > 0}; }

  void compute(const fracdem::ParticleState& P, fracdem::ContactTable& t) override {
    const long m = static_cast<long>(t.size());
    const std::uint32_t *I = t.i.data(), *J = t.j.data();
    const double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data();
    const double *r = P.radius.data(), *mass = P.mass.data();
    const bool rot = P.has_rotations && !t.ti.empty();
    const double* om = rot ? P.omega.data() : nullptr;
    double *ov = t.overlap.data(), *fn = t.normal_force.data(), *fxi = t.fxi.data(), *fyi = t.fyi.data();
    double* ti = rot ? t.ti.data() : nullptr;
    double* tj = rot ? t.tj.data() : nullptr;
    const double k4 = 4.0 / 3.0 * estar_, gn = gn_, mu = mu_, gt = gt_;
    const bool friction = mu > 0 && gt > 0;
    fracdem::parallel_for(m, [=](long c) {
      const std::uint32_t i = I[c], j = J[c];
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      const double l2 = dx * dx + dy * dy;
      const double reach = r[i] + r[j];
      if (l2 >= reach * reach) {
        ov[c] = 0.0;
        fn[c] = fxi[c] = fyi[c] = 0.0;
        if (rot) ti[c] = tj[c] = 0.0;
        return;
      }
      const double l = std::sqrt(l2);
      const double d = reach - l;
      const double nx = dx / l, ny = dy / l;
      const double rstar = r[i] * r[j] / reach;
      const double meff = mass[i] * mass[j] / (mass[i] + mass[j]);
      // Relative velocity of j with respect to i at the contact point.
      const double ai = r[i] - 0.5 * d, aj = r[j] - 0.5 * d;  // lever arms along ±n
      double vrx = vx[j] - vx[i], vry = vy[j] - vy[i];
      if (rot) {  // ω × a with a_i = ai n, a_j = −aj n
        vrx += -om[j] * (-aj * ny) - (-om[i] * (ai * ny));
        vry += om[j] * (-aj * nx) - om[i] * (ai * nx);
      }
      const double vn = vrx * nx + vry * ny;  // > 0 separating
      double f = k4 * std::sqrt(rstar) * d * std::sqrt(d) - gn * meff * vn;
      f = std::max(f, 0.0);
      double ft = 0.0;  // tangential force on j along t = (−n_y, n_x)
      if (friction) {
        const double vt = -vrx * ny + vry * nx;
        const double cap = mu * f;
        ft = std::clamp(-meff * gt * vt, -cap, cap);
      }
      // Force on j: f n + ft t; on i the opposite.
      const double fjx = f * nx - ft * ny, fjy = f * ny + ft * nx;
      ov[c] = d;
      fn[c] = f;
      fxi[c] = -fjx;
      fyi[c] = -fjy;
      if (rot) {
        // Moments of the tangential force about the centres: (a × F), n × t = 1.
        ti[c] = -ai * ft;
        tj[c] = -aj * ft;
      }
    });
  }

  double energy(const fracdem::ParticleState& P, const fracdem::ContactTable& t) const override {
    double e = 0;
    for (std::size_t c = 0; c < t.size(); ++c) {
      const std::uint32_t i = t.i[c], j = t.j[c];
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
      const double reach = P.radius[i] + P.radius[j];
      const double d = reach - std::sqrt(dx * dx + dy * dy);
      if (d <= 0) continue;
      const double rstar = P.radius[i] * P.radius[j] / reach;
      e += 8.0 / 15.0 * estar_ * std::sqrt(rstar) * d * d * std::sqrt(d);  // ∫ F_n dδ
    }
    return e;
  }

 private:
  double E_, nu_, gn_, mu_, gt_, estar_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::contact, "hertz_disk", "1.0.0", HertzDisk,
               "Hertz contact of disks with damping and Coulomb friction, seed Eq. 4, PHYSICS.md §2.1")
