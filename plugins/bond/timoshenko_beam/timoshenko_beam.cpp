// Corotational 2D Timoshenko beam (Wittel et al. Eqs. 2–3, docs/physics.md "Timoshenko
// beam").
// The chord from i to j is the element axis at every step; the end rotations
// are measured relative to it: φ_i = (θ_i − θ_i0) − (ψ − ψ0), wrapped to [−π, π].
// Flexibilities a = l0/(EA), b = l0/(κGA), c = l0³/(EI); Φ = 12 b/c. κ is the
// shear correction factor: the shear area is κA. The default κ = 1 takes the
// full section (as Wittel et al. do); 5/6 is the usual value for a rectangle.
// k_b = EI/(l0³(1+Φ)).
//   axial, on i along n:  (l − l0)/a                (tension pulls i towards j)
//   moment on i:          M_i = −k_b l0² ((4+Φ) φ_i + (2−Φ) φ_j)
//   moment on j:          M_j = −k_b l0² ((2−Φ) φ_i + (4+Φ) φ_j)
//   shear on j along t:   F_t,j = −(M_i + M_j)/l    (on i the opposite)
// The shear from the moments and the current length makes the element exactly
// conservative: forces and moments are minus the gradient of
//   E = (l − l0)²/(2a) + ½ [φ_i φ_j] k_b l0² [[4+Φ, 2−Φ], [2−Φ, 4+Φ]] [φ_i φ_j]ᵀ,
// so rigid motions of any size give zero load and angular momentum is kept.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Angle reduced to [−π, π]. θ − θ0 grows without bound on a spinning fragment,
// so one subtraction of 2π is not enough; the common case stays branch-cheap.
inline double wrap(double a) {
  if (a >= -kPi && a <= kPi) return a;
  return std::remainder(a, 2 * kPi);
}

class TimoshenkoBeam final : public fracdem::BondLaw {
 public:
  explicit TimoshenkoBeam(const fracdem::Params& p) : E_(p.number("E")), where_(p.where()) {
    G_ = p.has("G") ? p.number("G") : E_ / p.number("b_over_a");
    kappa_ = p.number("shear_factor");
    if (p.has("width") && p.has("A"))
      throw std::runtime_error(where_ + ": give width or A and I, not both");
    if (p.has("width")) {
      const double h = p.number("width");
      A_ = h;  // unit thickness
      I_ = h * h * h / 12.0;
    } else if (p.has("A")) {
      A_ = p.number("A");
      I_ = p.number("I");
    }
  }

  static void describe(fracdem::Schema& s) {
    s.number("E").unit("Pa").positive().required().doc("Young's modulus of the beam material");
    s.number("G").unit("Pa").positive().doc("shear modulus; if absent G = E / b_over_a");
    s.number("b_over_a").unit("1").positive().fallback(2.0).doc(
        "ratio of shear to axial flexibility b/a = E/G (Wittel et al.'s default 2: G = E/2); used without G");
    s.number("shear_factor").unit("1").positive().max(1.0).fallback(1.0).doc(
        "shear correction factor κ: the shear area is κA (1: the full section, as Wittel et al.; 5/6 for a "
        "rectangular section)");
    s.number("width").unit("m").positive().doc(
        "beam width h at unit thickness: A = h, I = h³/12; or give A and I; neither when the model gives every "
        "bond its own width (wood walls)");
    s.number("A").unit("m^2").positive().doc("cross-section area (with I, instead of width)");
    s.number("I").unit("m^4").positive().doc("second moment of area (with A, instead of width)");
    s.together("A", {"I"});
  }

  fracdem::Needs needs() const override { return {true}; }

  void init(fracdem::World& w, fracdem::BondTable& t) override {
    const auto& P = w.particles;
    const std::size_t m = t.size();
    const bool own = !t.width.empty(), given = A_ > 0;
    if (own && given)
      throw std::runtime_error(where_ + ": the model gives every bond of this block its own width; drop width (or A "
                                        "and I) here");
    if (!own && !given)
      throw std::runtime_error(where_ + ": needs width, or A and I: the model gives these bonds no width");
    psi0_.resize(m);
    ka_.resize(m);
    kd_.resize(m);
    ko_.resize(m);
    for (std::size_t b = 0; b < m; ++b) {
      const double dx = P.x[t.j[b]] - P.x[t.i[b]], dy = P.y[t.j[b]] - P.y[t.i[b]];
      psi0_[b] = std::atan2(dy, dx);
      const double l0 = t.rest_length[b];
      const double A = own ? t.width[b] : A_, I = own ? t.width[b] * t.width[b] * t.width[b] / 12.0 : I_;
      const double phi = 12.0 * E_ * I / (kappa_ * G_ * A * l0 * l0);  // Φ = 12 b/c, shear area κA
      const double kb = E_ * I / (l0 * l0 * l0 * (1.0 + phi));
      ka_[b] = E_ * A / l0;                 // 1/a
      kd_[b] = kb * l0 * l0 * (4.0 + phi);  // diagonal bending stiffness
      ko_[b] = kb * l0 * l0 * (2.0 - phi);  // coupling
    }
  }

  void compute(const fracdem::ParticleState& P, fracdem::BondTable& t) override {
    const long m = static_cast<long>(t.size());
    const std::uint32_t* I = t.i.data();
    const std::uint32_t* J = t.j.data();
    const double* l0 = t.rest_length.data();
    const std::uint8_t* broken = t.broken.data();
    const double *x = P.x.data(), *y = P.y.data(), *th = P.theta.data(), *th0 = P.theta0.data();
    const double *psi0 = psi0_.data(), *ka = ka_.data(), *kd = kd_.data(), *ko = ko_.data();
    double *strain = t.strain.data(), *axial = t.axial_force.data(), *shear = t.shear_force.data();
    double *fxi = t.fxi.data(), *fyi = t.fyi.data(), *ti = t.ti.data(), *tj = t.tj.data();
    double *phii = t.phi_i.data(), *phij = t.phi_j.data();
    fracdem::parallel_for(m, [=](long b) {
      const std::uint32_t i = I[b], j = J[b];
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      const double l = std::sqrt(dx * dx + dy * dy);
      const double il = 1.0 / l;
      const double nx = dx * il, ny = dy * il;
      const double chord = wrap(std::atan2(dy, dx) - psi0[b]);
      const double pi = wrap(th[i] - th0[i] - chord);
      const double pj = wrap(th[j] - th0[j] - chord);
      const double on = broken[b] == 0 ? 1.0 : 0.0;  // a broken beam carries nothing
      const double fa = on * ka[b] * (l - l0[b]);
      const double mi = -on * (kd[b] * pi + ko[b] * pj);
      const double mj = -on * (ko[b] * pi + kd[b] * pj);
      const double ftj = -(mi + mj) * il;
      strain[b] = (l - l0[b]) / l0[b];
      phii[b] = pi;
      phij[b] = pj;
      axial[b] = fa;
      shear[b] = ftj;
      // Force on i: axial along +n, shear along −t (t = (−n_y, n_x)); j gets the opposite.
      fxi[b] = fa * nx + ftj * ny;
      fyi[b] = fa * ny - ftj * nx;
      ti[b] = mi;
      tj[b] = mj;
    });
  }

  double energy(const fracdem::ParticleState& P, const fracdem::BondTable& t) const override {
    // The quasi-static driver's relaxation checks call this every few steps: on
    // the team, in parallel_add's fixed blocks (the same sum for any thread count).
    return fracdem::parallel_add(static_cast<long>(t.size()), [&](long b, double& e) {
      if (!t.broken[b]) e += bond_energy(P, t, b);
    });
  }
  // The small-displacement limit of the energy above, over (x_i, y_i, θ_i,
  // x_j, y_j, θ_j) in the reference configuration (n, t = (−n_y, n_x) of the
  // reference chord): Δl = n·(u_j − u_i), chord rotation ψ = t·(u_j − u_i)/l0,
  // φ_i = θ_i − ψ, φ_j = θ_j − ψ, so with the rows a = ∂Δl/∂q, g_i = ∂φ_i/∂q,
  // g_j = ∂φ_j/∂q: K = k_a a⊗a + k_d (g_i⊗g_i + g_j⊗g_j) + k_o (g_i⊗g_j + g_j⊗g_i),
  // the classical Timoshenko beam matrix with its shear correction Φ.
  int linear_stiffness_dofs() const override { return 3; }
  void linear_stiffness(const fracdem::ParticleState& P, const fracdem::BondTable& t, std::size_t b,
                        double* K) const override {
    const double dx = P.x0[t.j[b]] - P.x0[t.i[b]], dy = P.y0[t.j[b]] - P.y0[t.i[b]];
    const double l = std::sqrt(dx * dx + dy * dy), nx = dx / l, ny = dy / l;
    const double il0 = 1.0 / t.rest_length[b], tx = -ny * il0, ty = nx * il0;
    const double a[6] = {-nx, -ny, 0, nx, ny, 0};
    const double gi[6] = {tx, ty, 1, -tx, -ty, 0}, gj[6] = {tx, ty, 0, -tx, -ty, 1};
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        K[r * 6 + c] = ka_[b] * a[r] * a[c] + kd_[b] * (gi[r] * gi[c] + gj[r] * gj[c]) +
                       ko_[b] * (gi[r] * gj[c] + gj[r] * gi[c]);
  }

  bool gives_bond_energies() const override { return true; }
  void bond_energies(const fracdem::ParticleState& P, const fracdem::BondTable& t, double* out) const override {
    fracdem::parallel_for(static_cast<long>(t.size()), [&](long b) { out[b] = t.broken[b] ? 0.0 : bond_energy(P, t, b); });
  }

 private:
  // ½ k_a Δl² + ½ (k_d (φ_i² + φ_j²) + 2 k_o φ_i φ_j): the quadratic form of
  // the element's stiffness in its corotational coordinates (Wittel et al. Eqs. 2–3).
  double bond_energy(const fracdem::ParticleState& P, const fracdem::BondTable& t, long b) const {
    const double dx = P.x[t.j[b]] - P.x[t.i[b]], dy = P.y[t.j[b]] - P.y[t.i[b]];
    const double l = std::sqrt(dx * dx + dy * dy);
    const double chord = wrap(std::atan2(dy, dx) - psi0_[b]);
    const double pi = wrap(P.theta[t.i[b]] - P.theta0[t.i[b]] - chord);
    const double pj = wrap(P.theta[t.j[b]] - P.theta0[t.j[b]] - chord);
    const double dl = l - t.rest_length[b];
    return 0.5 * ka_[b] * dl * dl + 0.5 * (kd_[b] * (pi * pi + pj * pj) + 2.0 * ko_[b] * pi * pj);
  }
  double E_, G_, kappa_, A_ = 0, I_ = 0;  // A_ = 0: the model's per-bond widths
  std::string where_;
  std::vector<double> psi0_, ka_, kd_, ko_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::bond, "timoshenko_beam", "1.3.0", TimoshenkoBeam,
               "corotational 2D Timoshenko beam, Wittel et al. Eqs. 2-3, docs/physics.md \"Timoshenko beam\"")
