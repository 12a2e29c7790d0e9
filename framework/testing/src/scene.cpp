// Scenes, sessions, threads and perturbations for tests (fracdem/testing/scene.hpp).
#include "fracdem/testing/scene.hpp"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "fracdem/parallel.hpp"

namespace fracdem::testing {

namespace fs = std::filesystem;

CheckedScene load(const std::string& scene_text, const LoadOptions& opts) {
  return CheckedScene::from_text(scene_text, "test scene", opts);
}

Session session(const std::string& scene_text, const LoadOptions& opts) { return Session(load(scene_text, opts)); }

Session prepared(const std::string& scene_text, const LoadOptions& opts) {
  Session s = session(scene_text, opts);
  s.prepare();
  return s;
}

std::string lattice_scene(int nx, int ny, const std::string& blocks, std::uint64_t seed) {
  std::string s = "fracdem: 1\nseed: " + std::to_string(seed) +
                  "\nmodel: {type: triangular_lattice, nx: " + std::to_string(nx) + ", ny: " + std::to_string(ny) +
                  ", spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n";
  s += blocks;
  if (!blocks.empty() && blocks.back() != '\n') s += '\n';
  if (blocks.find("stop:") == std::string::npos) s += "stop: {max_steps: 1000000}\n";
  return s;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

Threads::Threads(int threads) {
  omp_set_num_threads(threads < 1 ? 1 : threads);
  set_parallel_grain(threads > 1 ? 1 : -1);
}

Threads::~Threads() {
  omp_set_num_threads(1);
  set_parallel_grain(-1);
}

namespace {

// splitmix64: the perturbation is a function of the seed alone.
struct Draw {
  std::uint64_t s;
  double operator()() {  // uniform in [-1, 1)
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
  }
};

}  // namespace

void perturb(Session& s, const Perturbation& pt) {
  if (s.prepared() || s.step_count() != 0)
    throw SessionError("fracdem::testing::perturb: the session has been prepared or stepped; perturb a freshly "
                       "built session, before prepare()");
  // The public API hands out the world read-only; a test moves the particles
  // of a session nobody has stepped yet. The World itself is not const (the
  // session's kernel owns it), so writing through it is well defined.
  auto& P = const_cast<World&>(s.world()).particles;
  Draw d{pt.seed};
  for (std::size_t p = 0; p < P.n; ++p) {
    const double dx = d(), dy = d(), dvx = d(), dvy = d(), dt = d(), dw = d();
    if (P.inv_mass_x[p] != 0) P.x[p] += pt.position * dx, P.vx[p] += pt.velocity * dvx;
    if (P.inv_mass_y[p] != 0) P.y[p] += pt.position * dy, P.vy[p] += pt.velocity * dvy;
    if (P.has_rotations && P.inv_inertia[p] != 0) P.theta[p] += pt.rotation * dt, P.omega[p] += pt.angular_velocity * dw;
  }
}

TemporaryFolder::TemporaryFolder(const std::string& label) {
  static std::atomic<unsigned> counter{0};
  const fs::path base = fs::temp_directory_path();
  for (;;) {
    const fs::path p = base / (label + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::error_code ec;
    if (fs::create_directory(p, ec)) {
      path_ = p.string();
      return;
    }
    if (ec) throw fs::filesystem_error("cannot make a temporary folder", p, ec);
  }
}

TemporaryFolder::~TemporaryFolder() {
  if (keep_) return;
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace fracdem::testing
