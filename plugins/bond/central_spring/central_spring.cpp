// Central spring (Wittel et al. Eq. 1, docs/physics.md "Central spring"):
// F_i = k (l - l0) n, k = E A / l0.
// Uses the current length, so any rigid rotation, however large, gives zero force.

#include <cmath>
#include <stdexcept>
#include <string>

#include "fracdem/plugin.hpp"
#include "fracdem/parallel.hpp"

namespace {

class CentralSpring final : public fracdem::BondLaw {
 public:
  explicit CentralSpring(const fracdem::Params& p) : where_(p.where()) {
    if (p.has("k")) k_ = p.number("k");
    else E_ = p.number("E"), width_ = p.has("width") ? p.number("width") : 0.0;
  }

  static void describe(fracdem::Schema& s) {
    s.number("k").unit("N/m").positive().doc("spring stiffness (per unit thickness); give k, or E with width");
    s.number("E").unit("Pa").positive().doc("Young's modulus of the bond material; k = E width / l0");
    s.number("width").unit("m").positive().doc(
        "bond width h (cross-section A = h at unit thickness); with E, unless the model gives every bond its width");
    s.exactly_one_of({"k", "E"});
    s.together("width", {"E"});
  }

  void init(fracdem::World&, fracdem::BondTable& t) override {
    const bool own = !t.width.empty();
    if (E_ > 0 && own && width_ > 0)
      throw std::runtime_error(where_ + ": the model gives every bond of this block its own width; drop width here");
    if (E_ > 0 && !own && !(width_ > 0))
      throw std::runtime_error(where_ + ": E needs width: the model gives these bonds no width");
    k_of_.resize(t.size());
    inv_l0_.resize(t.size());
    for (std::size_t b = 0; b < t.size(); ++b) {
      k_of_[b] = k_ > 0 ? k_ : E_ * (own ? t.width[b] : width_) / t.rest_length[b];
      inv_l0_[b] = 1.0 / t.rest_length[b];
    }
  }

  void compute(const fracdem::ParticleState& P, fracdem::BondTable& t) override {
    const long m = static_cast<long>(t.size());
    const std::uint32_t* I = t.i.data();
    const std::uint32_t* J = t.j.data();
    const double* l0 = t.rest_length.data();
    const double* k = k_of_.data();
    const double* inv_l0 = inv_l0_.data();
    const std::uint8_t* broken = t.broken.data();
    const double* x = P.x.data();
    const double* y = P.y.data();
    double* strain = t.strain.data();
    double* axial = t.axial_force.data();
    double* fxi = t.fxi.data();
    double* fyi = t.fyi.data();
    fracdem::parallel_for(m, [=](long b) {
      const double dx = x[J[b]] - x[I[b]];
      const double dy = y[J[b]] - y[I[b]];
      const double l = std::sqrt(dx * dx + dy * dy);
      const double eps = (l - l0[b]) * inv_l0[b];
      // Branch-free: a broken bond multiplies its stiffness by 0.
      const double f = (broken[b] == 0 ? k[b] : 0.0) * (l - l0[b]);  // tension > 0 pulls i towards j
      strain[b] = eps;
      axial[b] = f;
      const double s = f / l;
      fxi[b] = s * dx;
      fyi[b] = s * dy;
    });
  }

  double energy(const fracdem::ParticleState& P, const fracdem::BondTable& t) const override {
    // The quasi-static driver's relaxation checks call this every few steps: on
    // the team, in parallel_add's fixed blocks (the same sum for any thread count).
    return fracdem::parallel_add(static_cast<long>(t.size()), [&](long b, double& e) {
      if (!t.broken[b]) e += bond_energy(P, t, b);
    });
  }
  // k n⊗n over (x_i, y_i, x_j, y_j), n the unit vector i→j in the reference
  // configuration: the Hessian of ½ k (l − l0)² at l = l0 (the term
  // k (l − l0)/l (I − n⊗n) of the tangent vanishes there; one_break checks l = l0).
  int linear_stiffness_dofs() const override { return 2; }
  void linear_stiffness(const fracdem::ParticleState& P, const fracdem::BondTable& t, std::size_t b,
                        double* K) const override {
    const double dx = P.x0[t.j[b]] - P.x0[t.i[b]], dy = P.y0[t.j[b]] - P.y0[t.i[b]];
    const double l = std::sqrt(dx * dx + dy * dy), n[2] = {dx / l, dy / l};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) {
        const double v = k_of_[b] * n[r] * n[c];
        K[r * 4 + c] = K[(r + 2) * 4 + c + 2] = v;
        K[r * 4 + c + 2] = K[(r + 2) * 4 + c] = -v;
      }
  }

  bool gives_bond_energies() const override { return true; }
  void bond_energies(const fracdem::ParticleState& P, const fracdem::BondTable& t, double* out) const override {
    fracdem::parallel_for(static_cast<long>(t.size()), [&](long b) { out[b] = t.broken[b] ? 0.0 : bond_energy(P, t, b); });
  }

 private:
  // ½ k (l − l0)² (Wittel et al. Eq. 1).
  double bond_energy(const fracdem::ParticleState& P, const fracdem::BondTable& t, long b) const {
    const double dx = P.x[t.j[b]] - P.x[t.i[b]], dy = P.y[t.j[b]] - P.y[t.i[b]];
    const double d = std::sqrt(dx * dx + dy * dy) - t.rest_length[b];
    return 0.5 * k_of_[b] * d * d;
  }
  double k_ = 0, E_ = 0, width_ = 0;  // width_ = 0 with E: the model's per-bond widths
  std::string where_;
  std::vector<double> k_of_, inv_l0_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::bond, "central_spring", "1.2.0", CentralSpring,
               "central (axial) spring, Wittel et al. Eq. 1, docs/physics.md \"Central spring\"")
