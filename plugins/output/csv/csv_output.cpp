// CSV output: observables.csv (one row per observation, header first) and
// breaks.csv (one row per broken bond). Rows are flushed as written, so the
// files are complete up to the last observation after any exit.

#include <cstdio>
#include <stdexcept>
#include <string>

#include "fracdem/plugin.hpp"

namespace {

class CsvOutput final : public fracdem::Output {
 public:
  explicit CsvOutput(const fracdem::Params& p)
      : every_(p.integer("every")), breaks_(p.boolean("breaks")) {}
  ~CsvOutput() override { close_files(); }

  static void describe(fracdem::Schema& s) {
    s.integer("every").min(1).fallback(std::int64_t{100}).doc("steps between rows of observables.csv");
    s.boolean("breaks").fallback(true).doc("also write breaks.csv: step, time, element, position, cause of every break");
  }
  std::int64_t every() const override { return every_; }

  void open(const fracdem::OutputContext& ctx) override {
    obs_ = open_file(ctx.out_dir + "/observables.csv");
    if (breaks_) {
      brk_ = open_file(ctx.out_dir + "/breaks.csv");
      std::fputs("step,time,element,bond_law,family,bond,x,y,cause\n", brk_);
      std::fflush(brk_);
    }
  }

  void write(const fracdem::OutputContext& ctx) override {
    const auto& o = ctx.observables;
    if (!header_) {
      for (std::size_t k = 0; k < o.names.size(); ++k) std::fprintf(obs_, "%s%s", k ? "," : "", o.names[k].c_str());
      std::fputc('\n', obs_);
      header_ = true;
    }
    for (std::size_t k = 0; k < o.values.size(); ++k) std::fprintf(obs_, "%s%.12g", k ? "," : "", o.values[k]);
    std::fputc('\n', obs_);
    std::fflush(obs_);
    write_breaks(ctx);
  }

  void close(const fracdem::OutputContext& ctx) noexcept override {
    if (brk_) write_breaks(ctx);
    close_files();
  }

 private:
  static std::FILE* open_file(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + path);
    return f;
  }
  void write_breaks(const fracdem::OutputContext& ctx) {
    if (!brk_) return;
    const auto& br = ctx.world.breaks;
    for (; written_ < br.size(); ++written_) {
      const auto& e = br[written_];
      const std::string& fam = ctx.world.bonds[e.table].family;
      std::fprintf(brk_, "%lld,%.12g,%llu,%s,%s,%u,%.12g,%.12g,%s\n", static_cast<long long>(e.step), e.time,
                   static_cast<unsigned long long>(e.element), ctx.bond_law_names[e.table].c_str(),
                   fam.empty() ? "-" : fam.c_str(), e.bond, e.x, e.y, fracdem::to_string(e.cause));
    }
    std::fflush(brk_);
  }
  void close_files() {
    if (obs_) std::fclose(obs_), obs_ = nullptr;
    if (brk_) std::fclose(brk_), brk_ = nullptr;
  }

  std::int64_t every_;
  bool breaks_;
  bool header_ = false;
  std::FILE* obs_ = nullptr;
  std::FILE* brk_ = nullptr;
  std::size_t written_ = 0;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::output, "csv", "1.1.0", CsvOutput, "observables.csv and breaks.csv")
