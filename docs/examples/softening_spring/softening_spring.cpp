// A bilinear softening spring (a new material's bond law, written outside the
// fracdem tree): linear, F = k (l − l0), up to the strain eps_peak; beyond it the
// force falls linearly with the strain to zero at eps_fail (the cohesive law of a
// quasi-brittle material). Damage is irreversible: the law keeps the largest
// strain reached, and unloads along the secant to the origin. A spring whose
// strain reached eps_fail carries nothing more and is ended (World::break_bond),
// so the kernel's broken_in_two and breaks.csv see it.
//
// The history follows the kernel's contract (fracdem/plugin.hpp): compute() reads
// the committed largest strain and never changes it; commit(), after each
// accepted step, updates it and ends the springs that failed; save() and
// restore() carry it through a checkpoint. Without them a run restarted from a
// checkpoint starts again from undamaged springs: scene.yaml, which breaks in
// two at step 7879, restarted from a checkpoint at step 6000 breaks at 7875
// (from step 3000: at 7883). test_softening_spring.cpp shows the kit's restart
// check catching that (the source built with SOFTENING_SPRING_WITHOUT_CHECKPOINT,
// the version without save() and restore()) and passing with them.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"

namespace {

class SofteningSpring final : public fracdem::BondLaw {
 public:
  explicit SofteningSpring(const fracdem::Params& p)
      : k_(p.number("k")), peak_(p.number("eps_peak")), fail_(p.number("eps_fail")) {
    if (!(fail_ > peak_))
      throw std::runtime_error(p.where() + ".eps_fail: expected a strain beyond eps_peak = " + std::to_string(peak_) +
                               ", found " + std::to_string(fail_));
  }

  static void describe(fracdem::Schema& s) {
    s.number("k").unit("N/m").positive().required().doc("stiffness before softening (per unit thickness)");
    s.number("eps_peak").unit("1").positive().required().doc("strain at the peak force");
    s.number("eps_fail").unit("1").positive().required().doc("strain at which the force has fallen to zero");
  }

  bool has_history() const override { return true; }

  void init(fracdem::World&, fracdem::BondTable& t) override { max_strain_.assign(t.size(), 0.0); }

  void compute(const fracdem::ParticleState& P, fracdem::BondTable& t) override {
    for (std::size_t b = 0; b < t.size(); ++b) {
      const double dx = P.x[t.j[b]] - P.x[t.i[b]], dy = P.y[t.j[b]] - P.y[t.i[b]];
      const double l = std::hypot(dx, dy), l0 = t.rest_length[b];
      const double eps = (l - l0) / l0;
      const double f = t.broken[b] ? 0.0 : k_ * l0 * eps * secant(std::max(max_strain_[b], eps));
      t.strain[b] = eps;
      t.axial_force[b] = f;
      t.fxi[b] = f * dx / l;
      t.fyi[b] = f * dy / l;
    }
  }

  std::size_t commit(fracdem::World& w, std::uint32_t table) override {
    fracdem::BondTable& t = w.bonds[table];
    std::size_t ended = 0;
    for (std::size_t b = 0; b < t.size(); ++b) {
      if (t.broken[b]) continue;
      max_strain_[b] = std::max(max_strain_[b], t.strain[b]);
      if (max_strain_[b] >= fail_) {
        w.break_bond(table, static_cast<std::uint32_t>(b), fracdem::BreakCause::Other);
        ++ended;
      }
    }
    return ended;
  }

#ifndef SOFTENING_SPRING_WITHOUT_CHECKPOINT
  // Checkpoints: the largest strain is the one thing this law changes during a
  // run. init() has sized it for the freshly built scene, restore() refills it.
  void save(fracdem::CheckpointWriter& out) const override { out.put("max_strain", max_strain_); }
  void restore(const fracdem::CheckpointReader& in) override {
    in.get("max_strain", max_strain_, static_cast<long long>(max_strain_.size()));
  }
#endif

  double energy(const fracdem::ParticleState&, const fracdem::BondTable& t) const override {
    double e = 0;
    for (std::size_t b = 0; b < t.size(); ++b)
      if (!t.broken[b]) e += 0.5 * t.axial_force[b] * t.strain[b] * t.rest_length[b];
    return e;
  }

 private:
  // The secant stiffness factor after reaching the strain m: 1 up to the peak,
  // then the envelope force over the linear one, falling to 0 at eps_fail.
  double secant(double m) const {
    if (m <= peak_) return 1.0;
    if (m >= fail_) return 0.0;
    return peak_ * (fail_ - m) / ((fail_ - peak_) * m);
  }

  double k_, peak_, fail_;
  std::vector<double> max_strain_;
};

}  // namespace

#ifndef SOFTENING_SPRING_WITHOUT_CHECKPOINT
FRACDEM_PLUGIN(fracdem::family::bond, "softening_spring", "1.1.0", SofteningSpring,
               "bilinear softening spring with irreversible damage (out-of-tree example)")
#else
FRACDEM_PLUGIN(fracdem::family::bond, "softening_spring_without_checkpoint", "1.0.0", SofteningSpring,
               "the softening spring without save() and restore(): a restart loses its damage")
#endif
