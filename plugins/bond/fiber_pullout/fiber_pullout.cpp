// Three-phase fibre pull-out (Wittel et al. Fig. 17, "HPFRCC"; docs/physics.md "Fibre
// pull-out").
//
// A fibre is a central element between the particles i and j nearest its ends
// (it spans many particles), with rest length l0 (the bonded centres), width h_f
// (cross-section at unit thickness: the model's per-bond width, or `width`) and
// inclination Θ to the model plane (BondTable::inclination, 0 when the model
// gives none).
//
// Kinematics, off-axis pull-out (seed: "transforming the forces in the initial
// coordinate system of the fiber and applying the same pull-out law as for
// aligned fibers, but only with the force component F_x' acting in fiber
// direction"). The in-plane elongation Δ = l − l0 along the chord is the
// projection of the opening w along the fibre, so
//     w = Δ cos Θ,    F = F'(w) cos Θ     (F along the chord, tension > 0),
// and F dΔ = F' dw: the work done on the element is the fibre's. The in-plane
// curve of an inclined fibre is F(Δ) = cos Θ F'(Δ cos Θ), the aligned curve
// "scaled by cos Θ" (docs/physics.md "Fibre pull-out"; checked by
// tests/physics/test_fiber_pullout.cpp).
//
// Law in fibre coordinates, per fibre (L_c = cell_size turns Wittel et al.'s ratios
// d1/L_c and d_f/L_c into lengths):
//   k_f = E_f h_f / l0                         elastic stiffness, E_f A_f / L2D with A_f = h_f
//   ε1 = debond_strain (Wittel et al.'s d1/L_c, "the strain where debonding starts"),
//   w1 = ε1 l0,  F1 = k_f w1 = E_f h_f ε1
//   r = force_ratio (Wittel et al.'s F2/F1), F2 = r F1
//   d_f = hook_slip L_c (Wittel et al.'s d_f/L_c, the pull-out length of the hook)
//   L_e = l0 / (2 cos Θ)                       embedded length: half the fibre, the crack
//                                              at its middle (seed: "cracks always form in
//                                              the middle of a fiber")
// Choice for k_f: L2D is l0, the distance of the bonded centres (Wittel et al. move the fibre
// ends to the nearest particle centres "before their real initial length is
// calculated"), not the thrown length L_f cos Θ: the element's stiffness is that of
// the element as built, and the same l0 gives the strain column.
// With the slip s (irreversible pull-out displacement) the stiffness and the
// envelope force are
//   A (debonding)   s = 0:          k = k_f,                          F' = k_f w ≤ F1
//   B (hook)        0 ≤ s ≤ d_f:    k(s) = k_f (1 − (1 − r) s/d_f)    (seed: "the stiffness of
//                                   the fiber is decreased linearly with the pull-out length")
//                                   F_env(s) = F1 (1 − (1 − r) s/d_f), so F_env/k = w1
//   C (friction)    d_f ≤ s ≤ L_e:  k = r k_f (seed: "kept constant")
//                                   F_env(s) = F2 (1 − (s − d_f)/(L_e − d_f)) (shear lag:
//                                   "reduced linearly with the pull-out length")
// and the force is F' = k(s) (w − s) everywhere: on the envelope w = s + F_env(s)/k(s).
// The slip is a function of the largest opening ever reached, w_max:
//   s = 0 (w_max ≤ w1),  s = w_max − w1 (B, w_max ≤ w1 + d_f),
//   s = (w_max (L_e − d_f) − w1 L_e) / (L_e − d_f − w1) (C: w = s + w1 (1 − (s − d_f)/(L_e − d_f))
//   solved for s), reaching s = L_e at w_max = L_e.
// Unloading and reloading follow F' = k(s) (w − s) with the committed slip
// (docs/physics.md "Fibre pull-out": the current stiffness, no slip undone); the
// force is zero at w = s. Choice: below w = s (compression) the fibre pushes back elastically
// with the same stiffness k(s): Wittel et al. say nothing of compression, and a
// stiffness that stays the same on both sides keeps the element's energy a smooth
// function of w.
// Refused (init, naming the key and the bond): d_f ≥ L_e, and L_e − d_f ≤ w1, where
// w would not grow with s in C (the envelope snaps back and w_max no longer fixes s).
//
// The fibre ends (BreakCause::PullOut) when s reaches L_e, or `cutoff_slip` L_c when
// given (seed: "a cut off value for sudden pull-out"), and (BreakCause::FiberRupture)
// when `rupture_force` is given and F' ≥ it (seed: "a fiber failure criterion").
// debond_strain, force_ratio, hook_slip and rupture_force may be Weibull distributed
// (seed: "the pull-out law can be randomized with probability distributions like
// Eq. 7"), drawn per fibre from (scene seed, element id, stream).
//
// History: w_max per fibre, updated only in commit() (BondLaw::has_history), from the
// accepted state; compute() evaluates the trial slip from max(w_max, w) and changes
// nothing, so rejected steps and probes leave no trace.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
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

// Random streams of the four drawn parameters, so the parameters of one fibre
// are independent of each other and of any threshold drawn for the same
// element id; claimed in init() (World::random_streams), which refuses a clash.
constexpr std::uint64_t kStreamDebond = 0x4445424fULL;   // "DEBO"
constexpr std::uint64_t kStreamRatio = 0x46324631ULL;    // "F2F1"
constexpr std::uint64_t kStreamHook = 0x484f4f4bULL;     // "HOOK"
constexpr std::uint64_t kStreamRupture = 0x52555054ULL;  // "RUPT"

constexpr double kInf = std::numeric_limits<double>::infinity();

// One fibre's constants, fixed in init.
struct Fibre {
  double c;        // cos Θ
  double kf;       // E_f h_f / l0
  double w1;       // opening where debonding starts
  double r;        // F2/F1
  double df;       // hook pull-out length d_f
  double le;       // embedded length L_e
  double cut;      // slip of the sudden pull-out (∞: none)
  double rupture;  // rupture force (∞: none)
};

// Slip for the largest opening reached (header: the inverse of the envelope).
inline double slip_of(const Fibre& f, double wmax) {
  if (wmax <= f.w1) return 0.0;
  if (wmax <= f.w1 + f.df) return wmax - f.w1;
  return (wmax * (f.le - f.df) - f.w1 * f.le) / (f.le - f.df - f.w1);
}

inline double stiffness_of(const Fibre& f, double s) {
  return s < f.df ? f.kf * (1.0 - (1.0 - f.r) * s / f.df) : f.r * f.kf;
}

// Pulled out: the slip has reached the embedded length or the cut-off. w_max ≥ L_e
// is the same as s ≥ L_e in exact arithmetic and decides it without rounding.
inline bool pulled_out(const Fibre& f, double wmax, double s) { return wmax >= f.le || s >= f.le || s >= f.cut; }

class FiberPullout final : public fracdem::BondLaw {
 public:
  explicit FiberPullout(const fracdem::Params& p)
      : E_(p.number("E")),
        width_(p.has("width") ? p.number("width") : 0.0),
        cell_(p.number("cell_size")),
        debond_(p.distribution("debond_strain")),
        ratio_(p.distribution("force_ratio")),
        hook_(p.distribution("hook_slip")),
        where_(p.where()) {
    if (p.has("rupture_force")) rupture_ = p.distribution("rupture_force"), has_rupture_ = true;
    if (p.has("cutoff_slip")) cutoff_ = p.number("cutoff_slip");
  }

  static void describe(fracdem::Schema& s) {
    s.number("E").unit("Pa").required().positive().doc("Young's modulus E_f of the fibre; k_f = E_f h_f / l0");
    s.number("width").unit("m").positive().doc(
        "fibre width h_f (cross-section per unit thickness), unless the model gives every fibre its width");
    s.number("cell_size").unit("m").required().positive().doc(
        "lattice spacing L_c that turns Wittel et al.'s ratios d1/L_c and d_f/L_c into lengths");
    s.distribution("debond_strain").unit("1").required().positive().doc(
        "strain ε1 where debonding starts (Wittel et al.'s d1/L_c): end of phase A at F1 = E_f h_f ε1 (constant or Weibull)");
    s.distribution("force_ratio").unit("1").required().positive().max(1.0).doc(
        "force reduction factor F2/F1 over the hook phase B, in (0, 1]; phase C keeps the stiffness F2/F1 k_f "
        "(constant or Weibull)");
    s.distribution("hook_slip").unit("1").required().positive().doc(
        "pull-out length of the hook d_f/L_c (Wittel et al.'s d_f/L_c): the slip of phase B (constant or Weibull)");
    s.distribution("rupture_force").unit("N").positive().doc(
        "fibre rupture: the fibre breaks when its force F' along the fibre (at unit thickness, like axial_force) "
        "reaches this (constant or Weibull); omit for no rupture");
    s.number("cutoff_slip").unit("1").positive().doc(
        "sudden pull-out: the fibre ends once its slip reaches cutoff_slip L_c; omit to pull out fully");
  }

  bool has_history() const override { return true; }

  void init(fracdem::World& world, fracdem::BondTable& t) override {
    auto& streams = world.random_streams;
    streams.claim_number(kStreamDebond, "fiber_pullout/debond_strain", "bond/fiber_pullout");
    streams.claim_number(kStreamRatio, "fiber_pullout/force_ratio", "bond/fiber_pullout");
    streams.claim_number(kStreamHook, "fiber_pullout/hook_slip", "bond/fiber_pullout");
    streams.claim_number(kStreamRupture, "fiber_pullout/rupture_force", "bond/fiber_pullout");
    // The ends of a fibre (docs/physics.md "Fibre pull-out").
    world.break_causes.declare("pullout", {140, 86, 75}, "bond/fiber_pullout");
    world.break_causes.declare("fiber_rupture", {0, 0, 0}, "bond/fiber_pullout");
    // No fibres (a fibre content of 0): the model's width column is empty, and
    // there is no section to ask for.
    const bool own = !t.width.empty() || t.size() == 0;
    if (own && width_ > 0 && t.size() > 0)
      throw std::runtime_error(where_ + ".width: the model gives every fibre of this block its own width; drop width here");
    if (!own && !(width_ > 0))
      throw std::runtime_error(where_ + ": the model gives these fibres no width: give width");
    const std::size_t m = t.size();
    fib_.resize(m);
    wmax_.assign(m, 0.0);
    cause_.assign(m, 0);
    for (std::size_t b = 0; b < m; ++b) {
      auto bond = [&] {
        std::ostringstream os;
        os << "fibre " << b << " (element " << t.id[b] << ", particles " << t.i[b] << "–" << t.j[b] << ")";
        return os.str();
      };
      auto fail = [&](const std::string& key, const std::string& what) {
        throw std::runtime_error(where_ + "." + key + ": " + bond() + ": " + what);
      };
      const double l0 = t.rest_length[b];
      const double theta = t.inclination.empty() ? 0.0 : t.inclination[b];
      if (!(theta >= 0.0 && theta < 0.5 * M_PI)) {
        std::ostringstream os;
        os << "inclination " << theta << " rad is outside [0, π/2)";
        throw std::runtime_error(where_ + ": " + bond() + ": the model's " + os.str());
      }
      const std::uint64_t id = t.id[b];
      Fibre& f = fib_[b];
      f.c = std::cos(theta);
      const double h = own ? t.width[b] : width_;
      f.kf = E_ * h / l0;
      f.w1 = draw(debond_, world.seed, id, kStreamDebond) * l0;
      f.r = draw(ratio_, world.seed, id, kStreamRatio);
      f.df = draw(hook_, world.seed, id, kStreamHook) * cell_;
      f.le = l0 / (2.0 * f.c);
      f.cut = cutoff_ > 0 ? cutoff_ * cell_ : kInf;
      f.rupture = has_rupture_ ? draw(rupture_, world.seed, id, kStreamRupture) : kInf;
      std::ostringstream os;
      if (!(f.r > 0.0 && f.r <= 1.0)) {
        os << "F2/F1 = " << f.r << " drawn, outside (0, 1]: F2 may not exceed F1";
        fail("force_ratio", os.str());
      }
      if (!(f.df < f.le)) {
        os << "d_f = hook_slip L_c = " << f.df << " is not below the embedded length L_e = l0/(2 cos Θ) = " << f.le
           << ": the hook would pull out before the friction phase";
        fail("hook_slip", os.str());
      }
      if (!(f.le - f.df > f.w1)) {
        os << "the envelope snaps back in phase C: L_e − d_f = " << f.le - f.df << " ≤ w1 = debond_strain l0 = " << f.w1
           << " (L_e = l0/(2 cos Θ) = " << f.le << ", d_f = hook_slip L_c = " << f.df
           << "); lower debond_strain or hook_slip";
        fail("debond_strain", os.str());
      }
    }
  }

  void compute(const fracdem::ParticleState& P, fracdem::BondTable& t) override {
    const long m = static_cast<long>(t.size());
    const std::uint32_t* I = t.i.data();
    const std::uint32_t* J = t.j.data();
    const double* l0 = t.rest_length.data();
    const std::uint8_t* broken = t.broken.data();
    const Fibre* fib = fib_.data();
    const double* wmax = wmax_.data();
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
      const double d = l - l0[b];
      const Fibre& f = fib[b];
      const double fp = broken[b] ? 0.0 : fibre_force(f, d * f.c, wmax[b]);
      const double F = fp * f.c;  // back along the chord
      strain[b] = d / l0[b];
      axial[b] = F;
      const double s = F / l;  // tension > 0 pulls i towards j
      fxi[b] = s * dx;
      fyi[b] = s * dy;
    });
  }

  std::size_t commit(fracdem::World& world, std::uint32_t table) override {
    fracdem::BondTable& t = world.bonds[table];
    const auto& P = world.particles;
    const long m = static_cast<long>(t.size());
    const std::uint32_t* I = t.i.data();
    const std::uint32_t* J = t.j.data();
    const double* l0 = t.rest_length.data();
    const std::uint8_t* broken = t.broken.data();
    const Fibre* fib = fib_.data();
    double* wmax = wmax_.data();
    std::uint8_t* cause = cause_.data();
    const double* x = P.x.data();
    const double* y = P.y.data();
    // Decided in parallel, each fibre in its own slot; recorded serially in bond order.
    const long ended = fracdem::parallel_count(m, [=](long b) -> long {
      cause[b] = 0;
      if (broken[b]) return 0;
      const double dx = x[J[b]] - x[I[b]];
      const double dy = y[J[b]] - y[I[b]];
      const Fibre& f = fib[b];
      const double w = (std::sqrt(dx * dx + dy * dy) - l0[b]) * f.c;
      const double wm = std::max(wmax[b], w);
      wmax[b] = wm;
      const double s = slip_of(f, wm);
      if (pulled_out(f, wm, s)) cause[b] = static_cast<std::uint8_t>(BreakCause::PullOut);
      else if (stiffness_of(f, s) * (w - s) >= f.rupture) cause[b] = static_cast<std::uint8_t>(BreakCause::FiberRupture);
      return cause[b] != 0;
    });
    if (ended == 0) return 0;
    for (long b = 0; b < m; ++b)
      if (cause_[b]) world.break_bond(table, static_cast<std::uint32_t>(b), static_cast<BreakCause>(cause_[b]));
    return static_cast<std::size_t>(ended);
  }

  // ½ k(s) (w − s)², the part of the work that unloading gives back.
  double energy(const fracdem::ParticleState& P, const fracdem::BondTable& t) const override {
    // The quasi-static driver's relaxation checks call this every few steps: on
    // the team, in parallel_add's fixed blocks (the same sum for any thread count).
    return fracdem::parallel_add(static_cast<long>(t.size()), [&](long b, double& e) {
      if (t.broken[b]) return;
      const double dx = P.x[t.j[b]] - P.x[t.i[b]], dy = P.y[t.j[b]] - P.y[t.i[b]];
      const Fibre& f = fib_[b];
      const double w = (std::sqrt(dx * dx + dy * dy) - t.rest_length[b]) * f.c;
      const double wm = std::max(wmax_[b], w);
      const double s = slip_of(f, wm);
      if (pulled_out(f, wm, s)) return;
      e += 0.5 * stiffness_of(f, s) * (w - s) * (w - s);
    });
  }

  // The committed slip history: the largest opening of every fibre.
  void save(fracdem::CheckpointWriter& out) const override { out.put("w_max", wmax_); }
  void restore(const fracdem::CheckpointReader& in) override {
    in.get("w_max", wmax_, static_cast<long long>(wmax_.size()));
  }

 private:
  // F'(w) with the trial slip of max(w_max, w); zero once pulled out.
  static double fibre_force(const Fibre& f, double w, double wmax_committed) {
    const double wm = std::max(wmax_committed, w);
    const double s = slip_of(f, wm);
    if (pulled_out(f, wm, s)) return 0.0;
    return stiffness_of(f, s) * (w - s);
  }

  double E_, width_, cell_;
  Distribution debond_, ratio_, hook_, rupture_;
  bool has_rupture_ = false;
  double cutoff_ = 0;  // 0: no cut-off
  std::string where_;
  std::vector<Fibre> fib_;
  std::vector<double> wmax_;         // committed history: largest opening along the fibre
  std::vector<std::uint8_t> cause_;  // commit's scratch, sized once
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::bond, "fiber_pullout", "1.0.0", FiberPullout,
               "three-phase fibre pull-out (debonding, hook, friction), Wittel et al. Fig. 17, "
               "docs/physics.md \"Fibre pull-out\"")
