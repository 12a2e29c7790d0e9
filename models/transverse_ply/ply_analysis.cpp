// Observables of the transverse ply (docs/models/transverse_ply.md, Wittel et al. Figs. 7, 8
// and 10), computed on every observation (every load step of a quasi-static run):
//   broken_bulk, broken_interface       broken elements of each kind
//   crack_clusters                      clusters of broken bulk bonds (micro cracks and cracks)
//   segmentation_cracks (N_seg)         tracked spanning clusters (crack_clusters.hpp)
//   mean_segment_length (⟨L⟩)           ply length / (N_seg + 1)
//   segment_aspect                      ⟨L⟩ / ply thickness
//   delamination_d1, delamination_d2    mean micro-delamination to the left and right of a crack
//                                       root, over the roots of every crack at both interfaces
//   delaminated_bottom, _top, delaminated_fraction   broken share of each interface, the larger
//   effective_modulus (E_eff = 2 E_pot / (ε² V)), damage (d = E_eff / E0)
// E0 is E_eff at the first observation with ε ≠ 0: the pre-crack modulus of the
// whole model, free ends included, so d = 1 until something breaks (choose the
// strain step small enough that nothing breaks in the first one).
// With an output folder it also writes cracks.csv: per recorded observation,
// every crack with its position and the delaminations at both of its roots.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "crack_clusters.hpp"
#include "fracdem/output_file.hpp"
#include "fracdem/plugin.hpp"
#include "transverse_ply_groups.hpp"

namespace {

namespace tp = fracdem::transverse_ply;

class PlyAnalysis final : public fracdem::Analysis {
 public:
  explicit PlyAnalysis(const fracdem::Params& p)
      : bulk_(p.string("bulk_family")), interface_(p.string("interface_family")), where_(p.where()) {}
  ~PlyAnalysis() override { close(); }

  static void describe(fracdem::Schema& s) {
    s.string("bulk_family").fallback(std::string("bulk")).doc("bond family of the fibre–fibre springs");
    s.string("interface_family").fallback(std::string("interface")).doc("bond family of the fibre–rail springs");
  }

  void init(const fracdem::World& w) override {
    const auto& P = w.particles;
    auto bit = [&](const std::string& name) {
      for (std::size_t k = 0; k < w.group_names.size(); ++k)
        if (w.group_names[k] == name) return 1u << k;
      throw std::runtime_error(where_ + ": the model has no particle group '" + name +
                               "': this analysis reads the groups of the transverse_ply generator");
    };
    const std::uint32_t bottom = bit("bottom_row"), top = bit("top_row"), rail_bottom = bit("rail_bottom"),
                        rail_top = bit("rail_top"), ply = bit("ply");
    row_.assign(P.n, 1);
    double xmin = 1e300, xmax = -1e300;
    for (std::size_t p = 0; p < P.n; ++p) {
      if (P.group[p] & bottom) row_[p] = 0;
      if (P.group[p] & top) row_[p] = 2;
      if (P.group[p] & ply) xmin = std::min(xmin, P.x0[p]), xmax = std::max(xmax, P.x0[p]);
    }
    for (std::size_t t = 0; t < w.bonds.size(); ++t) {
      if (w.bonds[t].family == bulk_) bulk_tables_.push_back(t);
      if (w.bonds[t].family == interface_) interface_tables_.push_back(t);
    }
    if (bulk_tables_.empty() || interface_tables_.empty())
      throw std::runtime_error(where_ + ": needs the '" + bulk_ + "' and '" + interface_ +
                               "' bonds in bond blocks of their own (family: " + bulk_ + ", family: " + interface_ + ")");
    // The ply: n_x columns at pitch s √3/2, each standing for one pitch of length;
    // its thickness is the generator's section.
    const auto& t0 = w.bonds[bulk_tables_.front()];
    spacing_ = t0.rest_length.empty() ? 1.0 : t0.rest_length.front();
    length_ = xmax - xmin + spacing_ * std::sqrt(3.0) / 2;
    thickness_ = w.section_x;
    volume_ = length_ * thickness_;
    // Interface bonds of each side, sorted by the midpoint x of their reference positions.
    for (auto t : interface_tables_) {
      const auto& tab = w.bonds[t];
      for (std::uint32_t b = 0; b < tab.size(); ++b) {
        const auto i = tab.i[b], j = tab.j[b];
        const double xm = 0.5 * (P.x0[i] + P.x0[j]);
        const bool is_bottom = (P.group[i] | P.group[j]) & rail_bottom;
        const bool is_top = (P.group[i] | P.group[j]) & rail_top;
        if (is_bottom) bottom_.push_back({xm, t, b});
        if (is_top) top_.push_back({xm, t, b});
      }
    }
    auto by_x = [](const Ref& a, const Ref& b) { return a.xm < b.xm; };
    std::sort(bottom_.begin(), bottom_.end(), by_x);
    std::sort(top_.begin(), top_.end(), by_x);
    // Each interface bond stands for an equal share of the interface length.
    pitch_ = length_ / static_cast<double>(std::max<std::size_t>(1, std::max(bottom_.size(), top_.size())));
  }

  std::vector<std::string> columns() const override {
    return {"broken_bulk",         "broken_interface",   "crack_clusters",     "segmentation_cracks",
            "mean_segment_length", "segment_aspect",     "delamination_d1",    "delamination_d2",
            "delaminated_bottom",  "delaminated_top",    "delaminated_fraction", "effective_modulus",
            "damage"};
  }

  void evaluate(const fracdem::World& w, const fracdem::Observables& kernel, double* out) override {
    const auto& P = w.particles;
    broken_.clear();
    hinges_.clear();
    for (auto t : bulk_tables_) {
      const auto& tab = w.bonds[t];
      for (std::uint32_t b = 0; b < tab.size(); ++b) {
        if (tab.broken[b]) broken_.push_back({tab.i[b], tab.j[b], 0.5 * (P.x0[tab.i[b]] + P.x0[tab.j[b]]), tab.id[b]});
        else if (std::fabs(P.x0[tab.i[b]] - P.x0[tab.j[b]]) < 0.1 * tab.rest_length[b])
          hinges_.push_back({tab.i[b], tab.j[b]});  // along y: cannot bridge a crack opening along x
      }
    }
    auto row_of = [&](std::uint32_t node) { return row_[node]; };
    auto x_of = [&](std::uint32_t node) { return P.x0[node]; };
    const auto clusters = tp::crack_clusters(broken_, static_cast<std::uint32_t>(P.n), 2, row_of, hinges_);
    tracker_.update(broken_, clusters, 2, row_of, x_of);
    const int n_seg = static_cast<int>(tracker_.cracks().size());

    fill_side(w, bottom_, bottom_row_);
    fill_side(w, top_, top_row_);
    double d1 = 0, d2 = 0;
    roots_.clear();
    for (const auto& c : tracker_.cracks()) {
      const auto b = tp::delamination(bottom_row_, c.x_bottom, spacing_, pitch_);
      const auto t = tp::delamination(top_row_, c.x_top, spacing_, pitch_);
      d1 += b.d1 + t.d1;
      d2 += b.d2 + t.d2;
      roots_.push_back({b, t});
    }
    const double roots = 2.0 * std::max(n_seg, 1);
    const double mean_l = length_ / (n_seg + 1);
    auto broken_share = [](const std::vector<tp::InterfaceBond>& r) {
      double c = 0;
      for (const auto& b : r) c += b.broken;
      return r.empty() ? 0.0 : c / static_cast<double>(r.size());
    };
    const double fb = broken_share(bottom_row_), ft = broken_share(top_row_);
    std::size_t broken_interface = 0;
    for (auto t : interface_tables_)
      for (auto f : w.bonds[t].broken) broken_interface += f != 0;

    const double eps = kernel.get("strain"), epot = kernel.get("potential_energy");
    const double e_eff = eps != 0.0 ? 2.0 * epot / (eps * eps * volume_) : 0.0;
    if (e0_ == 0.0 && eps != 0.0 && e_eff > 0.0) e0_ = e_eff;
    const double damage = eps != 0.0 && e0_ > 0.0 ? e_eff / e0_ : 1.0;

    const double v[] = {static_cast<double>(broken_.size()), static_cast<double>(broken_interface),
                        static_cast<double>(clusters.size()), static_cast<double>(n_seg), mean_l,
                        mean_l / thickness_, d1 / roots, d2 / roots, fb, ft, std::max(fb, ft), e_eff, damage};
    std::copy(std::begin(v), std::end(v), out);
  }

  void check_resume(const std::string& out_dir) const override {
    fracdem::AppendFile::check_resumable(out_dir + "/cracks.csv", resume_bytes_);
  }

  // A restart cuts the file back to its length at the checkpoint and appends.
  void open(const std::string& out_dir) override {
    file_.open(out_dir + "/cracks.csv", resume_bytes_);
    if (resume_bytes_ <= 0) file_.append("step,load_step,strain,crack,x,x_bottom,x_top,d1_bottom,d2_bottom,d1_top,d2_top\n");
  }

  // What evaluate() accumulates: the cracks in the order they spanned (their
  // numbers in cracks.csv) and the undamaged modulus; and cracks.csv's length.
  void save(fracdem::CheckpointWriter& out) const override {
    std::vector<std::uint64_t> anchor;
    std::vector<double> x, xb, xt;
    for (const auto& c : tracker_.cracks()) anchor.push_back(c.anchor), x.push_back(c.x), xb.push_back(c.x_bottom),
                                            xt.push_back(c.x_top);
    out.put("crack_anchor", anchor);
    out.put("crack_x", x);
    out.put("crack_x_bottom", xb);
    out.put("crack_x_top", xt);
    out.put("e0", e0_);
    file_.sync();
    out.put("cracks_csv_bytes", static_cast<std::int64_t>(file_.is_open() ? file_.size() : 0));
  }
  void restore(const fracdem::CheckpointReader& in) override {
    std::vector<std::uint64_t> anchor;
    std::vector<double> x, xb, xt;
    in.get("crack_anchor", anchor);
    const long long n = static_cast<long long>(anchor.size());
    in.get("crack_x", x, n);
    in.get("crack_x_bottom", xb, n);
    in.get("crack_x_top", xt, n);
    std::vector<tp::Crack> cracks;
    for (long long k = 0; k < n; ++k) cracks.push_back({anchor[k], x[k], xb[k], xt[k]});
    tracker_.assign(std::move(cracks));
    e0_ = in.scalar<double>("e0");
    resume_bytes_ = in.scalar<std::int64_t>("cracks_csv_bytes");
  }

  void record(const fracdem::World& w, const fracdem::Observables& all) override {
    if (!file_.is_open()) return;
    const auto& cr = tracker_.cracks();
    // A dynamic run has no load steps: its load_step field stays empty.
    char load_step[24] = "";
    if (const double* ls = all.find("load_step")) std::snprintf(load_step, sizeof load_step, "%lld", static_cast<long long>(*ls));
    rows_.clear();
    char buf[512];
    for (std::size_t k = 0; k < cr.size() && k < roots_.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%lld,%s,%.12g,%zu,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n",
                    static_cast<long long>(w.step), load_step, all.get("strain"), k, cr[k].x, cr[k].x_bottom,
                    cr[k].x_top, roots_[k].bottom.d1, roots_[k].bottom.d2, roots_[k].top.d1, roots_[k].top.d2);
      rows_ += buf;
    }
    if (!rows_.empty()) file_.append(rows_);  // one write of whole rows (fracdem/output_file.hpp)
  }

  void close() noexcept override { file_.close(); }

 private:
  struct Ref {
    double xm;
    std::size_t table;
    std::uint32_t bond;
  };
  struct Roots {
    tp::Delamination bottom, top;
  };
  void fill_side(const fracdem::World& w, const std::vector<Ref>& refs, std::vector<tp::InterfaceBond>& out) const {
    out.resize(refs.size());
    for (std::size_t k = 0; k < refs.size(); ++k)
      out[k] = {refs[k].xm, w.bonds[refs[k].table].broken[refs[k].bond] != 0};
  }

  std::string bulk_, interface_, where_;
  std::vector<std::size_t> bulk_tables_, interface_tables_;
  std::vector<int> row_;
  std::vector<Ref> bottom_, top_;
  std::vector<tp::InterfaceBond> bottom_row_, top_row_;
  std::vector<tp::BrokenBond> broken_;
  std::vector<tp::Hinge> hinges_;
  std::vector<Roots> roots_;
  tp::CrackTracker tracker_;
  double spacing_ = 1, length_ = 1, thickness_ = 1, volume_ = 1, pitch_ = 0.5, e0_ = 0;
  long long resume_bytes_ = 0;  // from restore()
  fracdem::AppendFile file_;
  std::string rows_;  // reused: no allocation per observation once grown
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::analysis, "transverse_ply", "1.0.0", PlyAnalysis,
               "segmentation cracks, segment length, micro-delaminations and damage of the transverse ply, "
               "docs/models/transverse_ply.md")
