// CSV output: observables.csv (one row per observation, header first) and
// breaks.csv (one row per broken bond). Every write goes to the file in one
// write(2) of whole rows (fracdem/output_file.hpp), so the files are complete
// up to the last observation after any exit, a SIGKILL or a full disk
// included: never a row cut in half.
// A checkpoint records how long each file was; a restart cuts the files back
// to that length and appends, so the rows continue without gap or duplicate.

#include <cstdio>
#include <string>

#include "fracdem/output_file.hpp"
#include "fracdem/plugin.hpp"

namespace {

class CsvOutput final : public fracdem::Output {
 public:
  explicit CsvOutput(const fracdem::Params& p)
      : every_(p.integer("every")), breaks_(p.boolean("breaks")) {}

  static void describe(fracdem::Schema& s) {
    s.integer("every").min(1).fallback(std::int64_t{100}).doc("steps between rows of observables.csv");
    s.boolean("breaks").fallback(true).doc("also write breaks.csv: step, time, element, position, cause of every break");
  }
  std::int64_t every() const override { return every_; }

  void check_resume(const fracdem::OutputContext& ctx) const override {
    fracdem::AppendFile::check_resumable(ctx.out_dir + "/observables.csv", resume_obs_);
    if (breaks_) fracdem::AppendFile::check_resumable(ctx.out_dir + "/breaks.csv", resume_brk_);
  }

  void open(const fracdem::OutputContext& ctx) override {
    obs_.open(ctx.out_dir + "/observables.csv", resume_obs_);
    if (breaks_) {
      brk_.open(ctx.out_dir + "/breaks.csv", resume_brk_);
      if (resume_brk_ <= 0) brk_.append("step,time,element,bond_law,family,bond,x,y,cause\n");
    }
  }

  void write(const fracdem::OutputContext& ctx) override {
    const auto& o = ctx.observables;
    row_.clear();
    if (!header_) {
      for (std::size_t k = 0; k < o.names.size(); ++k) (row_ += k ? "," : "") += o.names[k];
      row_ += '\n';
    }
    char buf[40];
    for (std::size_t k = 0; k < o.values.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%s%.12g", k ? "," : "", o.values[k]);
      row_ += buf;
    }
    row_ += '\n';
    obs_.append(row_);
    header_ = true;  // only once written: a failed write leaves the file empty
    write_breaks(ctx);
  }

  void close(const fracdem::OutputContext& ctx) noexcept override {
    try {
      if (brk_.is_open()) write_breaks(ctx);
    } catch (...) {
    }
    obs_.close();
    brk_.close();
  }

  void save(fracdem::CheckpointWriter& out) const override {
    obs_.sync();
    brk_.sync();
    out.put("observables_bytes", static_cast<std::int64_t>(obs_.size()));
    out.put("breaks_bytes", static_cast<std::int64_t>(brk_.size()));
    out.put("header", header_);
    out.put("breaks_written", static_cast<std::uint64_t>(written_));
  }
  void restore(const fracdem::CheckpointReader& in) override {
    resume_obs_ = in.scalar<std::int64_t>("observables_bytes");
    resume_brk_ = in.scalar<std::int64_t>("breaks_bytes");
    if (resume_obs_ < 0 || resume_brk_ < 0)
      throw fracdem::CheckpointError(in.file() + ": csv: negative file lengths (" + std::to_string(resume_obs_) +
                                     ", " + std::to_string(resume_brk_) + "): the file was edited or damaged");
    header_ = in.scalar<bool>("header");
    written_ = in.scalar<std::uint64_t>("breaks_written");
  }

 private:
  void write_breaks(const fracdem::OutputContext& ctx) {
    if (!brk_.is_open()) return;
    const auto& br = ctx.world.breaks;
    if (written_ >= br.size()) return;
    row_.clear();
    char buf[512];
    for (std::size_t k = written_; k < br.size(); ++k) {
      const auto& e = br[k];
      const std::string& fam = ctx.world.bonds[e.table].family;
      std::snprintf(buf, sizeof buf, "%lld,%.12g,%llu,%s,%s,%u,%.12g,%.12g,%s\n", static_cast<long long>(e.step), e.time,
                    static_cast<unsigned long long>(e.element), ctx.bond_law_names[e.table].c_str(),
                    fam.empty() ? "-" : fam.c_str(), e.bond, e.x, e.y, ctx.world.break_causes.name(e.cause).c_str());
      row_ += buf;
    }
    brk_.append(row_);
    written_ = br.size();  // only once written: a failed write tries these rows again
  }

  std::int64_t every_;
  bool breaks_;
  bool header_ = false;
  fracdem::AppendFile obs_, brk_;
  std::size_t written_ = 0;
  long long resume_obs_ = 0, resume_brk_ = 0;  // from restore(): lengths to cut back to
  std::string row_;                             // reused: no allocation per row once grown
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::output, "csv", "1.2.0", CsvOutput, "observables.csv and breaks.csv")
