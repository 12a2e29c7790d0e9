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
// included: leave complete files. Each row goes to the file whole (one fwrite
// and a flush), so the file is valid up to its last row after any exit. Its
// place in the file is state that changes during a run: save() records the
// length written, and a restarted run cuts the file back to it in open() and
// appends, so rows neither repeat nor go missing.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "fracdem/plugin.hpp"

namespace {

class EnergyTable final : public fracdem::Output {
 public:
  explicit EnergyTable(const fracdem::Params& p) : every_(p.integer("every")) {}

  static void describe(fracdem::Schema& s) {
    s.integer("every").min(1).fallback(std::int64_t{100}).doc("steps between rows of energies.csv");
  }
  std::int64_t every() const override { return every_; }

  void open(const fracdem::OutputContext& ctx) override {
    path_ = ctx.out_dir + "/energies.csv";
    if (resume_ > 0) {  // restarted: the rows up to the checkpoint are there, the rest goes
      std::error_code ec;
      const auto have = std::filesystem::file_size(path_, ec);
      if (ec || have < static_cast<std::uintmax_t>(resume_))
        throw std::runtime_error("cannot continue " + path_ + ": the checkpoint was written when it had " +
                                 std::to_string(resume_) + " bytes; restart into the run's own output folder");
      std::filesystem::resize_file(path_, static_cast<std::uintmax_t>(resume_));
    }
    file_ = std::fopen(path_.c_str(), resume_ > 0 ? "ab" : "wb");
    if (!file_) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
    bytes_ = resume_;
    if (bytes_ == 0) put("step,time,kinetic,potential,total\n");
  }

  void write(const fracdem::OutputContext& ctx) override {
    const double ek = ctx.observables.get("kinetic_energy"), ep = ctx.observables.get("potential_energy");
    char row[160];
    std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,%.17g,%.17g\n", static_cast<long long>(ctx.world.step),
                  ctx.world.time, ek, ep, ek + ep);
    put(row);
  }

  void close(const fracdem::OutputContext&) noexcept override {
    if (file_) std::fclose(file_), file_ = nullptr;
  }

  void save(fracdem::CheckpointWriter& out) const override { out.put("bytes", bytes_); }
  void restore(const fracdem::CheckpointReader& in) override { resume_ = in.scalar<std::int64_t>("bytes"); }

 private:
  void put(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
      throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
    bytes_ += static_cast<std::int64_t>(text.size());
  }

  std::int64_t every_;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::int64_t bytes_ = 0;   // written so far: the checkpoint's place in the file
  std::int64_t resume_ = 0;  // from restore(): the length to cut back to
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::output, "energy_table", "1.0.0", EnergyTable,
               "energies.csv: kinetic, potential and total energy (out-of-tree example)")
