// An energy table, an output written outside the fracdem tree: energies.csv,
// one row every `every` steps,
//   step, time, kinetic, potential, total,   total = kinetic + potential,
// E_kin = Σ ½ m |v|² (+ ½ I ω²) and E_pot the elastic energy of the bonds,
// contacts and walls, as the kernel measures them (observables kinetic_energy
// and potential_energy). Without damping and loading the total is conserved
// to the integrator's accuracy: the table shows the energy balance at a glance.
//
// The contract (fracdem/plugin.hpp, Output): open() once before the first
// write, write() on the steps it is due (every() steps; load steps in a
// quasi-static run) and at the end of a run, close() on every exit, an error
// included: leave complete files. The rows go through the kernel's file layer
// (fracdem/output_file.hpp, AppendFile): each one whole in one write, cut back
// if a write fails half-way (a full disk), so the file is valid up to its last
// row after any exit. Its place in the file is state that changes during a
// run: save() records the length written; a restart asks check_resume()
// before touching any file, then open() cuts the file back to that length
// and appends, so rows neither repeat nor go missing.

#include <cstdio>
#include <string>

#include "fracdem/output_file.hpp"
#include "fracdem/plugin.hpp"

namespace {

class EnergyTable final : public fracdem::Output {
 public:
  explicit EnergyTable(const fracdem::Params& p) : every_(p.integer("every")) {}

  static void describe(fracdem::Schema& s) {
    s.integer("every").min(1).fallback(std::int64_t{100}).doc("steps between rows of energies.csv");
  }
  std::int64_t every() const override { return every_; }

  void check_resume(const fracdem::OutputContext& ctx) const override {
    fracdem::AppendFile::check_resumable(ctx.out_dir + "/energies.csv", resume_);
  }

  void open(const fracdem::OutputContext& ctx) override {
    file_.open(ctx.out_dir + "/energies.csv", resume_);  // resume_ = 0: a new file
    if (resume_ == 0) file_.append("step,time,kinetic,potential,total\n");
  }

  void write(const fracdem::OutputContext& ctx) override {
    const double ek = ctx.observables.get("kinetic_energy"), ep = ctx.observables.get("potential_energy");
    char row[160];
    std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,%.17g,%.17g\n", static_cast<long long>(ctx.world.step),
                  ctx.world.time, ek, ep, ek + ep);
    file_.append(row);
  }

  void close(const fracdem::OutputContext&) noexcept override { file_.close(); }

  void save(fracdem::CheckpointWriter& out) const override {
    file_.sync();  // on disk before the checkpoint names its length
    out.put("bytes", static_cast<std::int64_t>(file_.size()));
  }
  void restore(const fracdem::CheckpointReader& in) override { resume_ = in.scalar<std::int64_t>("bytes"); }

 private:
  std::int64_t every_;
  fracdem::AppendFile file_;
  std::int64_t resume_ = 0;  // from restore(): the length to cut back to
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::output, "energy_table", "1.0.0", EnergyTable,
               "energies.csv: kinetic, potential and total energy (out-of-tree example)")
