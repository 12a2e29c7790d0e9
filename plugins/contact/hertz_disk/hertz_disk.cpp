// Hertz contact of disks (Wittel et al. Eq. 4, docs/physics.md "Hertz contact of disks").
// Overlap δ = r_i + r_j − l > 0, 1/R* = 1/r_i + 1/r_j, and the two materials mixed as
// 1/E* = (1 − ν_i²)/E_i + (1 − ν_j²)/E_j; normal force F_n = (4/3) E* √R* δ^(3/2),
// repulsive (Wittel et al. print 3/4 and the opposite overlap sign, both misprints;
// docs/physics.md derives the corrected law). Optional viscous normal damping
// −γ_n m_eff v_n (the total normal force is kept ≥ 0: contacts do not pull), and
// Coulomb friction with tangential damping,
// |F_t| = min(m_eff γ_t |v_t|, μ F_n) against the tangential sliding velocity at the
// contact point (rotations included). Friction gives moments, so the law asks for
// rotational degrees of freedom only when some μ > 0 and γ_t > 0 (or kt_ratio > 0).
// Static friction (kt_ratio > 0, Cundall–Strack tangential spring): the pair keeps
// an elastic tangential displacement ξ (ContactTable::slip, across rebuilds),
// ξ ← ξ + v_t Δt, |ξ| ≤ μ F_n / k_t, F_t = clamp(−k_t ξ − γ_t m_eff v_t, ±μ F_n),
// k_t = kt_ratio · dF_n/dδ = kt_ratio · 2 E* √(R* δ); ξ = 0 when the pair separates.
// Without it (Wittel et al.'s law) a loaded packing creeps at v = F_t / (m_eff γ_t).
// The law itself (force, stiffness, damping, friction, slip clamp, energy) is
// fracdem/contact_law.hpp, shared with polygon_overlap and the walls; this file
// has the disk geometry (δ, n, the lever arms) and the materials.
//
// Materials: E, nu (and mu) of the block are material 0, that of every particle no
// `materials` entry selects. Each entry {group, E, nu[, mu]} is a further material;
// init() gives every particle the index of the last entry whose group holds its
// reference position (later entries win where groups overlap), and an entry whose
// group selects no particle is an error. A pair mixes the compliances
// c = (1 − ν²)/E precomputed per material, E* = 1/(c_i + c_j), and takes the smaller
// friction coefficient, μ = min(μ_i, μ_j) (the weaker surface decides when the pair
// slides, as YADE's FrictMat does); an entry without mu has the block's mu. γ_n and γ_t
// stay global: they are rates of the pair, not properties of one material.
// Without `materials` the loop is the one-material loop, E* = E / (2 (1 − ν²)) as a
// constant: the same cost and bit for bit the same forces as before materials existed.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/contact_law.hpp"
#include "fracdem/parallel.hpp"
#include "fracdem/plugin.hpp"

namespace {

struct Material {
  double compliance = 0;  // (1 − ν²)/E
  double mu = 0;
  fracdem::GroupSelector group;  // entries only
  std::string where;             // "contacts[0].materials[1]", for messages
};

class HertzDisk final : public fracdem::ContactLaw {
 public:
  explicit HertzDisk(const fracdem::Params& p)
      : E_(p.number("E")), nu_(p.number("nu")), gn_(p.number("gamma_n")), mu_(p.number("mu")),
        gt_(p.number("gamma_t")), kt_(p.number("kt_ratio")) {
    estar_ = fracdem::contact::hertz_modulus(E_, nu_);
    Material base;  // material 0: every particle no entry selects
    base.compliance = fracdem::contact::hertz_compliance(E_, nu_);
    base.mu = mu_;
    base.where = p.where();
    materials_.push_back(std::move(base));
    for (const auto& m : p.list("materials")) {
      const double E = m.number("E"), nu = m.number("nu");
      materials_.push_back(Material{fracdem::contact::hertz_compliance(E, nu), m.has("mu") ? m.number("mu") : mu_,
                                    m.group("group"), m.where()});
    }
    if (materials_.size() > kMaxMaterials)
      throw std::runtime_error(p.where() + ".materials: " + std::to_string(materials_.size() - 1) +
                               " entries; at most " + std::to_string(kMaxMaterials - 1) + " are supported");
    for (const auto& m : materials_) mu_max_ = std::max(mu_max_, m.mu);
  }

  static void describe(fracdem::Schema& s) {
    s.number("E").unit("Pa").positive().required().doc(
        "Young's modulus of the particles no materials entry selects (material 0)");
    s.number("nu").unit("1").min(-1, true).max(0.5).required().doc(
        "Poisson ratio of the particles no materials entry selects");
    s.number("gamma_n").unit("1/s").non_negative().fallback(0.0).doc("normal damping rate: force −γ_n m_eff v_n");
    s.number("mu").unit("1").non_negative().fallback(0.0).doc(
        "Coulomb friction coefficient of material 0 and of entries without mu; a pair takes min(μ_i, μ_j)");
    s.number("gamma_t").unit("1/s").non_negative().fallback(0.0).doc(
        "tangential damping rate: |F_t| = min(m_eff γ_t |v_t|, μ F_n)");
    s.number("kt_ratio").unit("1").non_negative().fallback(0.0).doc(
        "static friction: tangential spring k_t = kt_ratio × normal stiffness 2 E* √(R* δ); 0: viscous friction only (seed)");
    s.list("materials", [](fracdem::Schema& m) {
       m.group("group").required().doc("particles of this material, chosen by name or reference position");
       m.number("E").unit("Pa").positive().required().doc("Young's modulus of the group's particles");
       m.number("nu").unit("1").min(-1, true).max(0.5).required().doc("Poisson ratio of the group's particles");
       m.number("mu").unit("1").non_negative().doc("friction coefficient of the group's particles (default: the block's mu)");
     })
        .fallback(fracdem::ParamList{})
        .doc("further materials, by particle group; later entries win where groups overlap; a pair mixes "
             "1/E* = (1 − ν_i²)/E_i + (1 − ν_j²)/E_j");
  }

  fracdem::Needs needs() const override { return {mu_max_ > 0 && (gt_ > 0 || kt_ > 0)}; }

  void init(fracdem::World& w) override {
    const auto& P = w.particles;
    if (mu_max_ > 0 && kt_ > 0) w.contacts.keep_slip = true;
    material_.clear();
    if (materials_.size() == 1) return;  // one material: no per-particle index
    material_.assign(P.n, 0);
    compliance_.clear();
    mu_of_.clear();
    for (const auto& m : materials_) compliance_.push_back(m.compliance), mu_of_.push_back(m.mu);
    for (std::size_t k = 1; k < materials_.size(); ++k) {
      for (auto p : fracdem::select_members(w, materials_[k].group, materials_[k].where + ".group"))
        material_[p] = static_cast<std::uint16_t>(k);
    }
  }

  void compute(const fracdem::ParticleState& P, fracdem::ContactTable& t) override {
    if (material_.empty()) run<false>(P, t);
    else run<true>(P, t);
  }

  double energy(const fracdem::ParticleState& P, const fracdem::ContactTable& t) const override {
    const bool mixed = !material_.empty();
    // The quasi-static driver's relaxation checks call this every few steps: on
    // the team, in parallel_add's fixed blocks (the same sum for any thread count).
    return fracdem::parallel_add(static_cast<long>(t.size()), [&](long c, double& e) {
      const std::uint32_t i = t.i[c], j = t.j[c];
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
      const double d = P.radius[i] + P.radius[j] - std::sqrt(dx * dx + dy * dy);
      if (d <= 0) return;
      const double rstar = fracdem::contact::hertz_radius(P.radius[i], P.radius[j]);
      const double es =
          mixed ? fracdem::contact::hertz_modulus_mixed(compliance_[material_[i]], compliance_[material_[j]]) : estar_;
      e += fracdem::contact::hertz_energy(es, rstar, d);  // ∫ F_n dδ
    });
  }

 private:
  static constexpr std::size_t kMaxMaterials = 65535;  // indices are 16 bits

  // Mixed: E* and μ of each pair from the materials of its particles; otherwise the
  // block's constants (the loop as it was before materials).
  template <bool Mixed>
  void run(const fracdem::ParticleState& P, fracdem::ContactTable& t) {
    const long m = static_cast<long>(t.size());
    const std::uint32_t *I = t.i.data(), *J = t.j.data();
    const double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data();
    const double *r = P.radius.data(), *mass = P.mass.data();
    const bool rot = P.has_rotations && !t.ti.empty();
    const double* om = rot ? P.omega.data() : nullptr;
    double *ov = t.overlap.data(), *fn = t.normal_force.data(), *fxi = t.fxi.data(), *fyi = t.fyi.data();
    double* ti = rot ? t.ti.data() : nullptr;
    double* tj = rot ? t.tj.data() : nullptr;
    const std::uint16_t* mat = Mixed ? material_.data() : nullptr;
    const double* comp = Mixed ? compliance_.data() : nullptr;
    const double* muk = Mixed ? mu_of_.data() : nullptr;
    const double k4u = fracdem::contact::hertz_prefactor(estar_), mu_u = mu_, kt = kt_;
    const bool spring = mu_max_ > 0 && kt > 0 && t.keep_slip;
    const fracdem::contact::Law law{gn_, gt_, mu_max_ > 0 && (gt_ > 0 || spring), spring, t.dt};
    double* slip = spring ? t.slip.data() : nullptr;
    fracdem::parallel_for(m, [=](long c) {
      namespace contact = fracdem::contact;
      const std::uint32_t i = I[c], j = J[c];
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      const double l2 = dx * dx + dy * dy;
      const double reach = r[i] + r[j];
      if (l2 >= reach * reach) {
        ov[c] = 0.0;
        fn[c] = fxi[c] = fyi[c] = 0.0;
        if (rot) ti[c] = tj[c] = 0.0;
        if (spring) slip[c] = 0.0;  // apart: the tangential spring starts afresh
        return;
      }
      double k4 = k4u, mu = mu_u;
      if constexpr (Mixed) {
        const std::uint16_t a = mat[i], b = mat[j];
        k4 = contact::hertz_prefactor_mixed(comp[a], comp[b]);
        mu = std::min(muk[a], muk[b]);
      }
      const double l = std::sqrt(l2);
      const double d = reach - l;
      const double nx = dx / l, ny = dy / l;
      const double rstar = contact::hertz_radius(r[i], r[j]);
      const double meff = contact::effective_mass(mass[i], mass[j]);
      // Relative velocity of j with respect to i at the contact point, the
      // lever arms a_i = ai n and a_j = −aj n.
      const double ai = r[i] - 0.5 * d, aj = r[j] - 0.5 * d;
      const contact::Velocity v =
          rot ? contact::relative_velocity(vx[i], vy[i], om[i], ai * nx, ai * ny, vx[j], vy[j], om[j], -aj * nx, -aj * ny)
              : contact::relative_velocity(vx[i], vy[i], vx[j], vy[j]);
      double xi = spring ? slip[c] : 0.0;
      const contact::Response f = contact::respond(
          law, mu, contact::hertz_force(k4, rstar, d),
          [&] { return contact::hertz_tangential_stiffness(kt, k4, rstar, d); }, meff, nx, ny, v.x, v.y, xi);
      if (spring) slip[c] = xi;
      ov[c] = d;
      fn[c] = f.normal;
      fxi[c] = -f.fx;  // j gets f, i the opposite
      fyi[c] = -f.fy;
      if (rot) {
        // Moments of the tangential force about the centres: a × F with a ∥ n
        // and n × t = 1, so −ai F_t on i (which gets −F) and −aj F_t on j.
        ti[c] = -ai * f.tangential;
        tj[c] = -aj * f.tangential;
      }
    });
  }

  double E_, nu_, gn_, mu_, gt_, kt_, estar_;
  double mu_max_ = 0;                    // largest μ of all materials
  std::vector<Material> materials_;      // 0: the block's own; then the entries in order
  std::vector<std::uint16_t> material_;  // per particle; empty with one material
  std::vector<double> compliance_, mu_of_;  // per material
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::contact, "hertz_disk", "1.2.0", HertzDisk,
               "Hertz contact of disks with damping, Coulomb friction (optional tangential spring), per-group materials, Wittel et al. Eq. 4, "
               "docs/physics.md \"Hertz contact of disks\"")
