// Transverse ply model (issue 6, docs/models/transverse_ply.md): the generator's geometry,
// and runs of the small scene (shortened with --set) through the quasi-static
// driver: elastic response, damage and segmentation curves, and the interface
// strength deciding between delamination and segmentation.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "harness.hpp"

namespace fs = std::filesystem;
using fracdem::test::build;
using fracdem::test::read_csv;
using fracdem::test::source_file;
using fracdem::test::Table;

namespace {

const std::string kScene = "scenes/transverse_ply_small.yaml";

// Runs the small scene with the overrides; returns its observables.csv.
Table run_ply(const std::string& name, std::vector<std::string> set) {
  fracdem::SceneOptions o;
  o.set = std::move(set);
  auto b = build(source_file(kScene), o);
  const fs::path dir = fs::temp_directory_path() / ("fracdem_tp_" + name);
  const auto r = fracdem::test::run_quiet(b, dir.string());
  EXPECT_EQ(r.status, fracdem::RunStatus::Completed) << r.stop_reason;
  return read_csv((dir / "observables.csv").string());
}

}  // namespace

TEST(TransversePly, GeneratorBuildsTheFibreLatticeBetweenTwoRails) {
  fracdem::SceneOptions o;
  o.set = {"model.nx=12", "model.ny=5"};
  auto b = build(source_file(kScene), o);
  const auto& w = b.world();
  const auto& P = w.particles;
  const long nx = 12, ny = 5;
  ASSERT_EQ(P.n, static_cast<std::size_t>(nx * ny + 2 * (nx + 2)));  // rails reach one column past each end
  // r_f = s √(v_f √3 / (2π)) (Wittel et al. Eq. 11) with s = 1, v_f = 0.6.
  EXPECT_NEAR(P.radius[0], std::sqrt(0.6 * std::sqrt(3.0) / (2 * M_PI)), 1e-15);
  std::map<std::string, int> count;
  for (std::size_t p = 0; p < P.n; ++p)
    for (std::size_t k = 0; k < w.group_names.size(); ++k)
      if (P.group[p] & (1u << k)) ++count[w.group_names[k]];
  EXPECT_EQ(count["ply"], nx * ny);
  EXPECT_EQ(count["rails"], 2 * (nx + 2));
  EXPECT_EQ(count["rail_bottom"], nx + 2);
  EXPECT_EQ(count["bottom_row"], nx);
  EXPECT_EQ(count["top_row"], nx);
  // Every bond joins nearest neighbours (length s); a fibre away from the ends
  // has six of them, two or three of which reach a rail in the outer rows.
  ASSERT_EQ(w.bonds.size(), 2u);
  std::vector<int> degree(P.n, 0);
  for (const auto& t : w.bonds)
    for (std::size_t k = 0; k < t.size(); ++k) {
      EXPECT_NEAR(t.rest_length[k], 1.0, 1e-12);
      ++degree[t.i[k]], ++degree[t.j[k]];
      const bool rail_i = P.group[t.i[k]] & 1u, rail_j = P.group[t.j[k]] & 1u;
      EXPECT_FALSE(rail_i && rail_j) << "rails carry no bonds among themselves";
      EXPECT_EQ(t.family == "interface", rail_i || rail_j);
    }
  for (std::size_t p = 0; p < P.n; ++p) {
    const bool end = P.x0[p] < 0.1 || P.x0[p] > (nx - 1) * std::sqrt(3.0) / 2 - 0.1;
    if ((P.group[p] & (1u << 3)) && !end) {
      EXPECT_EQ(degree[p], 6) << "fibre " << p;
    }
  }
  EXPECT_NEAR(w.section_x, ny * 1.0, 1e-12);  // ply thickness n_y s
}

TEST(TransversePly, ElasticPlyKeepsItsModulusAndStressIsWorkConjugate) {
  // Fracture off: d stays 1 up to the geometric stiffening of central springs
  // (a bond at φ to the stretch has strain² ≈ ε² cos⁴φ (1 + ε sin²φ), relative
  // ε/4 for the ±30° bonds; 0.31 ε measured with relaxation; bound 0.5 ε), the
  // strain steps are exact, and the rails' reaction obeys Clapeyron's theorem
  // σ ε V / 2 = E_pot of a linear body in equilibrium, i.e. σ = E_eff ε (within
  // the same stiffening).
  const Table t = run_ply("elastic", {"model.nx=30", "fracture=[]", "quasi_static.max_strain=1e-3",
                                      "quasi_static.strain_step=1e-4", "quasi_static.until=[]"});
  ASSERT_EQ(t.size(), 11u);
  for (std::size_t k = 1; k < t.size(); ++k) {
    EXPECT_NEAR(t["strain"][k], 1e-4 * k, 1e-15);
    EXPECT_EQ(t["relaxed"][k], 1.0);
    EXPECT_NEAR(t["damage"][k], 1.0, 0.5 * t["strain"][k]);
    EXPECT_NEAR(t["stress"][k] / (t["effective_modulus"][k] * t["strain"][k]), 1.0, 0.5 * t["strain"][k]);
    EXPECT_EQ(t["broken_bonds"][k], 0.0);
  }
}

// Σ ½ k (l0 ε cos²φ)² / ε² over every bond (k = 1, φ the bond's angle to x):
// the energy of the affine field u = ε (x0 − c) on rails and fibres alike.
static double affine_energy(long nx) {
  fracdem::SceneOptions o;
  o.set = {"model.nx=" + std::to_string(nx)};
  auto b = build(source_file(kScene), o);
  double e = 0;
  const auto& P = b.world().particles;
  for (const auto& tab : b.world().bonds)
    for (std::size_t k = 0; k < tab.size(); ++k) {
      const double dx = P.x0[tab.j[k]] - P.x0[tab.i[k]], c2 = dx * dx / (tab.rest_length[k] * tab.rest_length[k]);
      e += 0.5 * (tab.rest_length[k] * c2) * (tab.rest_length[k] * c2);
    }
  return e;
}

TEST(TransversePly, RelaxedEnergyBelowTheAffineFieldByAnEndEffect) {
  // Minimum potential energy: the affine field is admissible (the rails follow
  // it), so the relaxed energy lies below its energy; the difference is the
  // free ends' relief, a fixed amount per end, so its share halves when the ply
  // doubles in length (1/length within 20 %).
  double deficit[2];
  const long nx[2] = {30, 60};
  for (int r = 0; r < 2; ++r) {
    const Table t = run_ply("affine" + std::to_string(nx[r]),
                            {"model.nx=" + std::to_string(nx[r]), "fracture=[]", "quasi_static.max_strain=5e-4",
                             "quasi_static.strain_step=1e-4", "quasi_static.until=[]"});
    const double bound = affine_energy(nx[r]);
    for (std::size_t k = 1; k < t.size(); ++k) {
      const double e2 = t["strain"][k] * t["strain"][k];
      EXPECT_LE(t["potential_energy"][k], bound * e2 * (1 + 0.5 * t["strain"][k]));
    }
    deficit[r] = 1.0 - t["potential_energy"].back() / (bound * t["strain"].back() * t["strain"].back());
  }
  EXPECT_GT(deficit[0], 0.0);
  EXPECT_NEAR(deficit[1] / deficit[0], 0.5, 0.1) << deficit[0] << " " << deficit[1];
}

TEST(TransversePly, DamageFallsAndSegmentationCracksAccumulate) {
  const Table t = run_ply("curves", {"model.nx=60"});
  ASSERT_GT(t.size(), 50u);
  std::size_t first_break = t.size();
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t["broken_bonds"][k] > 0) { first_break = k; break; }
  ASSERT_LT(first_break, t.size());
  ASSERT_GT(first_break, 5u) << "the first strain steps must be elastic to measure E0";
  for (std::size_t k = 0; k < first_break; ++k) EXPECT_NEAR(t["damage"][k], 1.0, 0.5 * t["strain"][k] + 1e-9);
  // Monotone: a step may stiffen by the geometric term only (0.5 Δε = 2.5e-5, tolerance 1e-4).
  for (std::size_t k = 1; k < t.size(); ++k) {
    EXPECT_LE(t["damage"][k], t["damage"][k - 1] + 1e-4) << "load step " << k;
    EXPECT_GE(t["segmentation_cracks"][k], t["segmentation_cracks"][k - 1]) << "load step " << k;
    EXPECT_NEAR(t["mean_segment_length"][k], t["mean_segment_length"][0] / (t["segmentation_cracks"][k] + 1), 1e-9);
  }
  EXPECT_GE(t["segmentation_cracks"].back(), 2.0);
  EXPECT_LT(t["damage"].back(), 0.5);
}

TEST(TransversePly, WeakInterfaceDelaminatesStrongInterfaceSegments) {
  // a_i = 0.3: the interface breaks first and delamination spreads from the free
  // ends over most of the interfaces (70 % here before the remaining bonds hold
  // the ply and one crack forms); a_i = 5: the bulk breaks first and cracks cut
  // the ply while the interfaces hold.
  const Table weak = run_ply("weak", {"model.nx=40", "fracture[1].strength_factor=0.3"});
  const Table strong = run_ply("strong", {"model.nx=40", "fracture[1].strength_factor=5"});
  auto first = [](const Table& t) {
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t["broken_bonds"][k] > 0) return k;
    return t.size();
  };
  const std::size_t fw = first(weak), fs_ = first(strong);
  ASSERT_LT(fw, weak.size());
  ASSERT_LT(fs_, strong.size());
  EXPECT_GT(weak["broken_interface"][fw], 0.0);
  EXPECT_EQ(weak["broken_bulk"][fw], 0.0);
  EXPECT_GE(weak["delaminated_fraction"].back(), 0.5);
  EXPECT_EQ(strong["broken_interface"][fs_], 0.0);
  EXPECT_GT(strong["broken_bulk"][fs_], 0.0);
  EXPECT_GE(strong["segmentation_cracks"].back(), 1.0);
  EXPECT_LT(strong["delaminated_fraction"].back(), 0.2);
}

TEST(TransversePly, OneAndTwoThreadsGiveByteIdenticalResults) {
  // Large enough (1500 fibres, 4600 bonds: above fracdem::kParallelGrain) that the
  // bond and fracture loops run on the thread team, long enough for segmentation
  // cracks to form; coarse strain steps keep it short (a run on two threads
  // slows down badly when ctest runs another test beside it).
  std::string out[2], cracks[2];
  for (int t = 0; t < 2; ++t) {
    const fs::path dir = fs::temp_directory_path() / ("fracdem_tp_threads" + std::to_string(t + 1));
    fs::remove_all(dir);
    int status = 0;
    const std::string log = fracdem::test::run_command(
        fracdem::test::fracdem_binary() + " run " + fracdem::test::source_dir() + "/" + kScene +
            " --quiet --set model.nx=150 --set quasi_static.max_strain=0.0075 --set quasi_static.strain_step=2e-4 "
            "--set quasi_static.quiet_steps=20 --set output[1].every=1000 --threads " +
            std::to_string(t + 1) + " --out " + dir.string(),
        status);
    ASSERT_EQ(status, 0) << log;
    auto slurp = [](const fs::path& p) {
      std::FILE* f = std::fopen(p.c_str(), "r");
      std::string s;
      char buf[4096];
      std::size_t n;
      while (f && (n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
      if (f) std::fclose(f);
      return s;
    };
    out[t] = slurp(dir / "observables.csv");
    cracks[t] = slurp(dir / "cracks.csv");
    fs::remove_all(dir);
  }
  ASSERT_GT(cracks[0].size(), 1000u) << "the comparison needs segmentation cracks";
  EXPECT_TRUE(out[0] == out[1]) << "observables.csv differs between --threads 1 and --threads 2";
  EXPECT_TRUE(cracks[0] == cracks[1]) << "cracks.csv differs between --threads 1 and --threads 2";
}
