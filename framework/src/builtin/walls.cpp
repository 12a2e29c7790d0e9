// Built-in rigid walls: a half-plane and a segment, moving at a prescribed
// constant velocity, with Hertz contact against disks (PHYSICS.md §2.1 with the
// wall rigid: R* = r, 1/E* = (1 − ν²)/E of the particles), normal damping and
// Coulomb friction as in hertz_disk. Each particle gets its own contribution
// (parallel), the wall's total is summed serially in particle order, so it is
// the same for any thread count.

#include <algorithm>
#include <cmath>
#include <vector>

#include "builtin.hpp"
#include "fracdem/parallel.hpp"

namespace fracdem {
namespace {

class RigidWall : public Wall {
 public:
  explicit RigidWall(const Params& p)
      : v_(p.vec2("velocity")), E_(p.number("E")), nu_(p.number("nu")), gn_(p.number("gamma_n")),
        mu_(p.number("mu")), gt_(p.number("gamma_t")) {
    estar_ = E_ / (1.0 - nu_ * nu_);
  }
  static void describe_material(Schema& s) {
    s.vec2("velocity").unit("m/s").fallback(Vec2{0, 0}).doc("constant velocity of the wall");
    s.number("E").unit("Pa").positive().required().doc("Young's modulus of the particles (the wall is rigid)");
    s.number("nu").unit("1").min(-1, true).max(0.5).required().doc("Poisson ratio of the particles");
    s.number("gamma_n").unit("1/s").non_negative().fallback(0.0).doc("normal damping rate: −γ_n m v_n");
    s.number("mu").unit("1").non_negative().fallback(0.0).doc("Coulomb friction coefficient");
    s.number("gamma_t").unit("1/s").non_negative().fallback(0.0).doc("tangential damping rate");
  }
  Needs needs() const override { return {mu_ > 0 && gt_ > 0}; }
  void init(World& w) override {
    fx_.assign(w.particles.n, 0.0);
    fy_.assign(w.particles.n, 0.0);
  }
  Vec2 force() const override { return total_; }

  void add_forces(World& w, double t) override {
    auto& P = w.particles;
    const long n = static_cast<long>(P.n);
    double *fx = P.fx.data(), *fy = P.fy.data(), *cfx = fx_.data(), *cfy = fy_.data();
    double* tq = P.has_rotations ? P.torque.data() : nullptr;
    const double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data(), *r = P.radius.data(),
                 *m = P.mass.data();
    const double* om = P.has_rotations ? P.omega.data() : nullptr;
    const double k4 = 4.0 / 3.0 * estar_, gn = gn_, mu = mu_, gt = gt_;
    const bool friction = mu > 0 && gt > 0 && tq;
    const Vec2 wv = v_;
    const RigidWall* self = this;
    parallel_for(n, [=](long p) {
      double nx, ny, dist;  // unit normal from the wall to the centre, and the distance
      cfx[p] = cfy[p] = 0.0;
      if (!self->closest(x[p], y[p], t, nx, ny, dist)) return;
      const double d = r[p] - dist;
      if (d <= 0) return;
      const double arm = r[p] - 0.5 * d;  // centre to contact point, along −n
      // Velocity of the particle's contact point relative to the wall.
      double vrx = vx[p] - wv.x, vry = vy[p] - wv.y;
      if (om) vrx += -om[p] * (-arm * ny), vry += om[p] * (-arm * nx);
      const double vn = vrx * nx + vry * ny;  // > 0 moving away from the wall
      double f = std::max(k4 * std::sqrt(r[p]) * d * std::sqrt(d) - gn * m[p] * vn, 0.0);
      double ft = 0.0;  // along t = (−n_y, n_x)
      if (friction) ft = std::clamp(-m[p] * gt * (-vrx * ny + vry * nx), -mu * f, mu * f);
      const double px = f * nx - ft * ny, py = f * ny + ft * nx;
      cfx[p] = px;
      cfy[p] = py;
      fx[p] += px;
      fy[p] += py;
      if (friction) tq[p] += -arm * ft;  // (−arm n) × (ft t)
    });
    Vec2 sum{0, 0};
    for (long p = 0; p < n; ++p) sum.x -= cfx[p], sum.y -= cfy[p];  // the wall gets the opposite
    total_ = sum;
  }

  double energy(const World& w, double t) const override {
    const auto& P = w.particles;
    double e = 0;
    for (std::size_t p = 0; p < P.n; ++p) {
      double nx, ny, dist;
      if (!closest(P.x[p], P.y[p], t, nx, ny, dist)) continue;
      const double d = P.radius[p] - dist;
      if (d > 0) e += 8.0 / 15.0 * estar_ * std::sqrt(P.radius[p]) * d * d * std::sqrt(d);
    }
    return e;
  }

 protected:
  // Normal (wall → centre) and distance of the point from the wall at time t;
  // false when the wall cannot touch it.
  virtual bool closest(double x, double y, double t, double& nx, double& ny, double& dist) const = 0;
  Vec2 v_;

 private:
  double E_, nu_, gn_, mu_, gt_, estar_;
  std::vector<double> fx_, fy_;
  Vec2 total_{0, 0};
};

// The half-plane behind the line through `point` with outward `normal`: particles
// on the normal's side touch it when closer than their radius; a centre behind
// the line is pushed out along the normal (overlap larger than the radius).
class HalfPlane final : public RigidWall {
 public:
  explicit HalfPlane(const Params& p) : RigidWall(p), p0_(p.vec2("point")) {
    const Vec2 n = p.vec2("normal");
    const double len = std::hypot(n.x, n.y);
    if (!(len > 0)) throw std::runtime_error(p.where() + ".normal: must not be [0, 0]");
    n_ = Vec2{n.x / len, n.y / len};
  }
  static void describe(Schema& s) {
    s.vec2("point").unit("m").required().doc("a point of the wall's surface at t = 0");
    s.vec2("normal").unit("1").required().doc("outward normal, pointing to where the particles are");
    describe_material(s);
  }

 protected:
  bool closest(double x, double y, double t, double& nx, double& ny, double& dist) const override {
    nx = n_.x, ny = n_.y;
    dist = (x - p0_.x - v_.x * t) * n_.x + (y - p0_.y - v_.y * t) * n_.y;
    return true;
  }

 private:
  Vec2 p0_, n_;
};

// A segment from a to b, touched from both sides and at its ends.
class Segment final : public RigidWall {
 public:
  explicit Segment(const Params& p) : RigidWall(p), a_(p.vec2("a")), b_(p.vec2("b")) {
    const double dx = b_.x - a_.x, dy = b_.y - a_.y;
    len2_ = dx * dx + dy * dy;
    if (!(len2_ > 0)) throw std::runtime_error(p.where() + ": a and b must differ");
  }
  static void describe(Schema& s) {
    s.vec2("a").unit("m").required().doc("first end at t = 0");
    s.vec2("b").unit("m").required().doc("second end at t = 0");
    describe_material(s);
  }

 protected:
  bool closest(double x, double y, double t, double& nx, double& ny, double& dist) const override {
    const double ax = a_.x + v_.x * t, ay = a_.y + v_.y * t;
    const double ex = b_.x - a_.x, ey = b_.y - a_.y;
    const double s = std::clamp(((x - ax) * ex + (y - ay) * ey) / len2_, 0.0, 1.0);
    const double dx = x - (ax + s * ex), dy = y - (ay + s * ey);
    dist = std::sqrt(dx * dx + dy * dy);
    if (dist == 0) return false;  // a centre exactly on the segment has no normal: skip it
    nx = dx / dist, ny = dy / dist;
    return true;
  }

 private:
  Vec2 a_, b_;
  double len2_;
};

}  // namespace
}  // namespace fracdem

using fracdem::HalfPlane;
using fracdem::Segment;
FRACDEM_BUILTIN(fracdem::family::wall, "half_plane", "1.0.0", HalfPlane,
                "rigid half-plane wall with Hertz contact, damping and friction; moves at constant velocity")
FRACDEM_BUILTIN(fracdem::family::wall, "segment", "1.0.0", Segment,
                "rigid segment wall with Hertz contact, damping and friction; moves at constant velocity")
