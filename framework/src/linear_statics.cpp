// Linear statics of the bonded lattice (linear_statics.hpp).

#include "linear_statics.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fracdem {

// A pivot of the LDLᵀ factorisation below this fraction of its diagonal entry
// is a mechanism: in exact arithmetic it is 0 (K is positive semi-definite, so
// a zero Schur complement means a null vector through that dof), in floating
// point it is the rounding of the elimination, ~1e-16 relative; a genuine
// pivot of a held lattice, on the unit diagonal of the scaled system, is a
// sizeable fraction of 1 (a slender beam's bending against its axial
// stiffness, (h/l)² ~ 1e-2 to 1e-4; a long chain's 1/N). 1e-9 lies between.
constexpr double kMechanismPivot = 1e-9;

struct LinearStatics::Factor {
  Eigen::SparseMatrix<double> K;             // K_ff, full pattern of every bond (broken ones hold zeros)
  std::vector<std::vector<std::int64_t>> slot;  // per table, per bond: value index of each (r, c), −1 outside K_ff
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  std::vector<std::int64_t> diag;            // value index of each diagonal entry
  bool analysed = false;
};

LinearStatics::~LinearStatics() = default;

namespace {
int bond_dofs(const BondLaw* law) { return law->linear_stiffness_dofs(); }
}  // namespace

LinearStatics::LinearStatics(const World& w, const PluginSet& plugins) : f_(std::make_unique<Factor>()) {
  const auto& P = w.particles;
  dpp_ = P.has_rotations ? 3 : 2;
  ndof_ = P.n * static_cast<std::size_t>(dpp_);
  free_index_.assign(ndof_, -1);
  for (std::size_t p = 0; p < P.n; ++p) {
    const bool fixed[3] = {P.inv_mass_x[p] == 0.0, P.inv_mass_y[p] == 0.0, P.has_rotations && P.inv_inertia[p] == 0.0};
    for (int c = 0; c < dpp_; ++c)
      if (!fixed[c]) free_index_[p * dpp_ + c] = static_cast<std::int64_t>(nfree_++);
  }
  // The pattern: every bond, intact or not, and every diagonal, so that the
  // symbolic analysis is done once and each solve only refactorises.
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t d = 0; d < ndof_; ++d)
    if (free_index_[d] >= 0) trip.emplace_back(free_index_[d], free_index_[d], 0.0);
  auto element_dofs = [&](int nd, std::uint32_t i, std::uint32_t j, std::int64_t* dof) {
    for (int e = 0; e < 2; ++e)
      for (int c = 0; c < nd; ++c) dof[e * nd + c] = static_cast<std::int64_t>((e ? j : i) * dpp_ + c);
  };
  for (std::size_t t = 0; t < w.bonds.size(); ++t) {
    const int nd = bond_dofs(plugins.bond_laws[t]);
    const auto& tab = w.bonds[t];
    for (std::size_t b = 0; b < tab.size(); ++b) {
      std::int64_t dof[6];
      element_dofs(nd, tab.i[b], tab.j[b], dof);
      for (int r = 0; r < 2 * nd; ++r)
        for (int c = 0; c < 2 * nd; ++c)
          if (free_index_[dof[r]] >= 0 && free_index_[dof[c]] >= 0)
            trip.emplace_back(free_index_[dof[r]], free_index_[dof[c]], 0.0);
    }
  }
  auto& K = f_->K;
  K.resize(static_cast<long>(nfree_), static_cast<long>(nfree_));
  K.setFromTriplets(trip.begin(), trip.end());
  K.makeCompressed();
  auto index_of = [&](std::int64_t r, std::int64_t c) -> std::int64_t {
    const auto* outer = K.outerIndexPtr();
    const auto* inner = K.innerIndexPtr();
    const auto* lo = inner + outer[c];
    const auto* hi = inner + outer[c + 1];
    const auto* it = std::lower_bound(lo, hi, static_cast<int>(r));
    return it - inner;
  };
  f_->diag.resize(nfree_);
  for (std::size_t k = 0; k < nfree_; ++k) f_->diag[k] = index_of(static_cast<std::int64_t>(k), static_cast<std::int64_t>(k));
  f_->slot.resize(w.bonds.size());
  for (std::size_t t = 0; t < w.bonds.size(); ++t) {
    const int nd = bond_dofs(plugins.bond_laws[t]), ne = 2 * nd;
    const auto& tab = w.bonds[t];
    auto& slot = f_->slot[t];
    slot.assign(tab.size() * static_cast<std::size_t>(ne * ne), -1);
    for (std::size_t b = 0; b < tab.size(); ++b) {
      std::int64_t dof[6];
      element_dofs(nd, tab.i[b], tab.j[b], dof);
      for (int r = 0; r < ne; ++r)
        for (int c = 0; c < ne; ++c)
          if (free_index_[dof[r]] >= 0 && free_index_[dof[c]] >= 0)
            slot[b * static_cast<std::size_t>(ne * ne) + static_cast<std::size_t>(r * ne + c)] =
                index_of(free_index_[dof[r]], free_index_[dof[c]]);
    }
  }
}

std::vector<double> LinearStatics::prescribed(World& w, const PluginSet& plugins, double t) const {
  auto& P = w.particles;
  const auto x = P.x, y = P.y, th = P.theta, vx = P.vx, vy = P.vy, om = P.omega;
  for (auto* l : plugins.loadings)
    if (l->prescribes_motion()) l->apply(w, t);
  std::vector<double> up(ndof_, 0.0);
  for (std::size_t p = 0; p < P.n; ++p) {
    const double u[3] = {P.x[p] - P.x0[p], P.y[p] - P.y0[p], P.has_rotations ? P.theta[p] - P.theta0[p] : 0.0};
    for (int c = 0; c < dpp_; ++c)
      if (free_index_[p * dpp_ + c] < 0) up[p * dpp_ + c] = u[c];
  }
  P.x = x, P.y = y, P.theta = th, P.vx = vx, P.vy = vy, P.omega = om;
  return up;
}

LinearStatics::Solution LinearStatics::solve(const World& w, const PluginSet& plugins, const std::vector<double>& up) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto& P = w.particles;
  Solution s;
  s.unit.assign(ndof_, 0.0);
  s.rest.assign(ndof_, 0.0);
  for (std::size_t d = 0; d < ndof_; ++d)
    if (free_index_[d] < 0) s.unit[d] = up[d];

  // Fragments: union–find over the intact bonds; a fragment with no prescribed
  // component is at rest (its dofs leave the system).
  std::vector<std::uint32_t> root(P.n);
  std::iota(root.begin(), root.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  for (const auto& tab : w.bonds)
    for (std::size_t b = 0; b < tab.size(); ++b)
      if (!tab.broken[b]) {
        const std::uint32_t a = find(tab.i[b]), c = find(tab.j[b]);
        if (a != c) root[std::max(a, c)] = std::min(a, c);
      }
  std::vector<std::uint8_t> held(P.n, 0);
  for (std::size_t p = 0; p < P.n; ++p)
    for (int c = 0; c < dpp_; ++c)
      if (free_index_[p * dpp_ + c] < 0) held[find(static_cast<std::uint32_t>(p))] = 1;
  std::vector<std::uint8_t> fixed(nfree_, 0);  // K_ff rows replaced by identity (u = 0 there)
  {
    std::vector<double> sx(P.n, 0.0), sy(P.n, 0.0), cnt(P.n, 0.0);
    for (std::size_t p = 0; p < P.n; ++p) {
      const std::uint32_t r = find(static_cast<std::uint32_t>(p));
      if (held[r]) continue;
      sx[r] += P.x[p] - P.x0[p], sy[r] += P.y[p] - P.y0[p], cnt[r] += 1;
    }
    for (std::size_t p = 0; p < P.n; ++p) {
      const std::uint32_t r = find(static_cast<std::uint32_t>(p));
      if (held[r]) continue;
      // Rigidly translated back to its reference shape: stress free, where it was.
      s.rest[p * dpp_] = sx[r] / cnt[r];
      s.rest[p * dpp_ + 1] = sy[r] / cnt[r];
      for (int c = 0; c < dpp_; ++c) fixed[static_cast<std::size_t>(free_index_[p * dpp_ + c])] = 1, ++s.frozen;
    }
  }

  auto& K = f_->K;
  double* val = K.valuePtr();
  Eigen::VectorXd rhs(static_cast<long>(nfree_));
  std::vector<double> Ke(36);
  auto assemble = [&] {
    std::fill(val, val + K.nonZeros(), 0.0);
    rhs.setZero();
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      const BondLaw* law = plugins.bond_laws[t];
      const int nd = bond_dofs(law), ne = 2 * nd;
      const auto& tab = w.bonds[t];
      const auto& slot = f_->slot[t];
      for (std::size_t b = 0; b < tab.size(); ++b) {
        if (tab.broken[b]) continue;
        law->linear_stiffness(P, tab, b, Ke.data());
        std::int64_t dof[6];
        for (int e = 0; e < 2; ++e)
          for (int c = 0; c < nd; ++c) dof[e * nd + c] = static_cast<std::int64_t>((e ? tab.j[b] : tab.i[b]) * dpp_ + c);
        for (int r = 0; r < ne; ++r) {
          const std::int64_t fr = free_index_[dof[r]];
          if (fr < 0 || fixed[fr]) continue;
          for (int c = 0; c < ne; ++c) {
            const std::int64_t fc = free_index_[dof[c]];
            const double k = Ke[r * ne + c];
            if (fc < 0) rhs[fr] -= k * up[dof[c]];  // −K_fp u_p
            else if (!fixed[fc]) val[slot[b * ne * ne + r * ne + c]] += k;
          }
        }
      }
    }
    for (std::size_t k = 0; k < nfree_; ++k)
      if (fixed[k]) val[f_->diag[k]] = 1.0, rhs[static_cast<long>(k)] = 0.0;
  };
  // Zero-stiffness dofs first (an exact zero pivot stops the factorisation),
  // then mechanisms from the pivots: pinned, refactorised, until none is left.
  // The system is scaled to a unit diagonal (Jacobi), so that the pivot test
  // and the shift are dimensionless whatever the units of translations and
  // rotations: K' = S K S, S = diag(K_kk)^(−1/2), u = S y with K' y = S f.
  assemble();
  for (std::size_t k = 0; k < nfree_; ++k)
    if (!fixed[k] && !(val[f_->diag[k]] > 0.0)) fixed[k] = 1, ++s.pinned;
  Eigen::VectorXd S(static_cast<long>(nfree_));
  auto scale = [&] {
    assemble();
    for (std::size_t k = 0; k < nfree_; ++k) S[static_cast<long>(k)] = 1.0 / std::sqrt(val[f_->diag[k]]);
    for (long c = 0; c < K.outerSize(); ++c)
      for (auto q = K.outerIndexPtr()[c]; q < K.outerIndexPtr()[c + 1]; ++q) val[q] *= S[K.innerIndexPtr()[q]] * S[c];
    rhs = rhs.cwiseProduct(S);
  };
  scale();
  if (!f_->analysed) f_->ldlt.analyzePattern(K), f_->analysed = true;
  for (int round = 0;; ++round) {
    f_->ldlt.setShift(0.0);
    f_->ldlt.factorize(K);
    const bool ok = f_->ldlt.info() == Eigen::Success;
    // A zero Schur complement exactly stops the factorisation; shifted by a
    // rounding-sized amount it shows as a tiny pivot instead.
    if (!ok) f_->ldlt.setShift(1e-14), f_->ldlt.factorize(K);
    std::size_t found = 0;
    const auto& D = f_->ldlt.vectorD();
    const auto& perm = f_->ldlt.permutationP().indices();
    for (std::size_t k = 0; k < nfree_; ++k)
      if (!fixed[k] && std::fabs(D[perm[static_cast<long>(k)]]) < kMechanismPivot) fixed[k] = 1, ++found;
    if (ok && found == 0) break;
    if (found == 0 || round == 32)
      throw std::runtime_error("linear statics: the stiffness matrix is not positive semi-definite (a bond law's "
                               "linear_stiffness is wrong)");
    s.pinned += found;
    scale();
  }
  const Eigen::VectorXd uf = S.cwiseProduct(f_->ldlt.solve(rhs));
  for (std::size_t d = 0; d < ndof_; ++d)
    if (free_index_[d] >= 0) s.unit[d] = uf[free_index_[d]];
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

void LinearStatics::set_state(World& w, const Solution& s, double lambda) const {
  auto& P = w.particles;
  for (std::size_t p = 0; p < P.n; ++p) {
    const std::size_t d = p * static_cast<std::size_t>(dpp_);
    P.x[p] = P.x0[p] + lambda * s.unit[d] + s.rest[d];
    P.y[p] = P.y0[p] + lambda * s.unit[d + 1] + s.rest[d + 1];
    P.vx[p] = P.vy[p] = 0.0;
    if (P.has_rotations) P.theta[p] = P.theta0[p] + lambda * s.unit[d + 2] + s.rest[d + 2], P.omega[p] = 0.0;
  }
}

void LinearStatics::element_response(const World& w, const PluginSet& plugins, const std::vector<double>& u,
                                     std::uint32_t t, std::uint32_t b, double& eps, double& phi_i,
                                     double& phi_j) const {
  const auto& P = w.particles;
  const auto& tab = w.bonds[t];
  const std::size_t i = tab.i[b], j = tab.j[b], di = i * dpp_, dj = j * dpp_;
  const double dx = P.x0[j] - P.x0[i], dy = P.y0[j] - P.y0[i], l = std::sqrt(dx * dx + dy * dy);
  const double nx = dx / l, ny = dy / l, dux = u[dj] - u[di], duy = u[dj + 1] - u[di + 1];
  const double il0 = 1.0 / tab.rest_length[b];
  eps = (nx * dux + ny * duy) * il0;
  phi_i = phi_j = 0.0;
  if (dpp_ == 3 && plugins.bond_laws[t]->linear_stiffness_dofs() == 3) {
    const double psi = (-ny * dux + nx * duy) * il0;
    phi_i = u[di + 2] - psi;
    phi_j = u[dj + 2] - psi;
  }
}

}  // namespace fracdem
