// A linear spring–dashpot contact of disks (Cundall and Strack 1979), a contact
// law written outside the fracdem tree. For a candidate pair i < j,
//   δ = r_i + r_j − |x_j − x_i|                 overlap (the pair touches while δ > 0)
//   n = (x_j − x_i) / |x_j − x_i|               normal from i to j
//   v_n = (v_j − v_i) · n                       normal relative velocity (< 0 approaching)
//   F_n = max(0, k_n δ − c_n v_n)               repulsive only: a contact never pulls
//   c_n = 2 ζ √(k_n m_eff),  m_eff = m_i m_j / (m_i + m_j)
// j is pushed along +n and i along −n. A head-on impact is a damped oscillator
// of frequency ω = √(k_n / m_eff): it lasts about π / (ω √(1 − ζ²)) and, but for
// the clamp at F_n = 0, rebounds with the coefficient of restitution
// e = exp(−π ζ / √(1 − ζ²)) whatever the impact velocity. The stored elastic
// energy is ½ k_n δ². No friction, so no moments.
//
// The contract (fracdem/plugin.hpp, ContactLaw): compute() fills every pair's
// slots, zero for a pair that does not touch, writing only that pair's slots
// (the kernel gathers them per particle in a fixed order: bit-identical on any
// number of threads); the law keeps no state of its own, so it has nothing to
// save in a checkpoint.

#include <cmath>

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"

namespace {

class LinearDashpot final : public fracdem::ContactLaw {
 public:
  explicit LinearDashpot(const fracdem::Params& p) : kn_(p.number("k_n")), zeta_(p.number("zeta")) {}

  static void describe(fracdem::Schema& s) {
    s.number("k_n").unit("N/m").positive().required().doc("normal stiffness k_n (per unit thickness)");
    s.number("zeta").unit("1").min(0).max(1, true).fallback(0.0).doc(
        "damping ratio ζ of the normal oscillation: restitution e = exp(−π ζ / √(1 − ζ²))");
  }

  void compute(const fracdem::ParticleState& P, fracdem::ContactTable& t) override {
    const long m = static_cast<long>(t.size());
    const std::uint32_t *I = t.i.data(), *J = t.j.data();
    const double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data();
    const double *r = P.radius.data(), *mass = P.mass.data();
    double *ov = t.overlap.data(), *fn = t.normal_force.data(), *fxi = t.fxi.data(), *fyi = t.fyi.data();
    double* ti = t.ti.empty() ? nullptr : t.ti.data();
    double* tj = t.tj.empty() ? nullptr : t.tj.data();
    const double kn = kn_, zeta = zeta_;
    fracdem::parallel_for(m, [=](long c) {
      const std::uint32_t i = I[c], j = J[c];
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      const double d = std::sqrt(dx * dx + dy * dy);
      const double delta = r[i] + r[j] - d;
      double f = 0, nx = 0, ny = 0;
      if (delta > 0 && d > 0) {
        nx = dx / d, ny = dy / d;
        const double vn = (vx[j] - vx[i]) * nx + (vy[j] - vy[i]) * ny;
        const double meff = mass[i] * mass[j] / (mass[i] + mass[j]);
        f = std::fmax(0.0, kn * delta - 2.0 * zeta * std::sqrt(kn * meff) * vn);
      }
      ov[c] = delta > 0 ? delta : 0.0;
      fn[c] = f;
      fxi[c] = -f * nx;
      fyi[c] = -f * ny;
      if (ti) ti[c] = 0.0, tj[c] = 0.0;
    });
  }

  double energy(const fracdem::ParticleState&, const fracdem::ContactTable& t) const override {
    // In parallel_add's fixed blocks: the same sum for any number of threads.
    const double* ov = t.overlap.data();
    return 0.5 * kn_ * fracdem::parallel_add(static_cast<long>(t.size()), [=](long c, double& e) { e += ov[c] * ov[c]; });
  }

 private:
  double kn_, zeta_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::contact, "linear_dashpot", "1.0.0", LinearDashpot,
               "linear spring-dashpot contact of disks, F_n = max(0, k_n δ − c_n v_n) (out-of-tree example)")
