// Built-in rigid walls: a half-plane and a segment, moving at a prescribed
// constant velocity.
// Disks: Hertz contact (docs/physics.md "Hertz contact of disks" with the wall
// rigid: R* = r, 1/E* = (1 − ν²)/E of the particles).
// Polygons: the overlap-area contact of docs/physics.md "Overlapping polygons"
// with the wall as the second body: F_n = E A / L_c with L_c = 2 r_eq, the limit of
// 1/L_c = (1/r_i + 1/r_j)/2 for r_j → ∞ (r_eq = √(area/π)); m_eff = m. The
// overlap is the polygon behind a half-plane's line, or the polygon ∩ the
// segment's rectangle of width `thickness` (a zero-area segment would carry no
// force, so segments need thickness > 0 against polygons); the force acts at the
// overlap centroid, along the wall normal (half-plane) or the contact-line normal
// (segment, docs/physics.md "Overlapping polygons"), so polygons get moments.
// Both: normal damping −γ_n m v_n and Coulomb friction as in the contact laws.
// The laws themselves (the Hertz and overlap forces and stiffnesses, L_c, r_eq,
// damping, friction, the tangential spring with its slip clamp, the energies)
// are fracdem/contact_law.hpp, shared with hertz_disk and polygon_overlap; this
// file has the walls' geometry and their per-particle history.
// Each particle gets its own contribution (parallel), the wall's total is summed
// serially in particle order, so it is the same for any thread count.

#include <algorithm>
#include <cmath>
#include <vector>

#include "builtin.hpp"
#include "fracdem/contact_law.hpp"
#include "fracdem/convex_overlap.hpp"
#include "fracdem/parallel.hpp"
#include "fracdem/polygon.hpp"

namespace fracdem {
namespace {

namespace contact = fracdem::contact;

class RigidWall : public Wall {
 public:
  explicit RigidWall(const Params& p)
      : v_(p.vec2("velocity")), E_(p.number("E")), nu_(p.number("nu")), gn_(p.number("gamma_n")),
        mu_(p.number("mu")), gt_(p.number("gamma_t")), kt_(p.number("kt_ratio")) {
    estar_ = contact::hertz_modulus_rigid(E_, nu_);
  }
  static void describe_material(Schema& s) {
    s.vec2("velocity").unit("m/s").fallback(Vec2{0, 0}).doc("constant velocity of the wall");
    s.number("E").unit("Pa").positive().required().doc("Young's modulus of the particles (the wall is rigid)");
    s.number("nu").unit("1").min(-1, true).max(0.5).required().doc("Poisson ratio of the particles");
    s.number("gamma_n").unit("1/s").non_negative().fallback(0.0).doc("normal damping rate: −γ_n m v_n");
    s.number("mu").unit("1").non_negative().fallback(0.0).doc("Coulomb friction coefficient");
    s.number("gamma_t").unit("1/s").non_negative().fallback(0.0).doc("tangential damping rate");
    s.number("kt_ratio").unit("1").non_negative().fallback(0.0).doc(
        "static friction: tangential spring k_t = kt_ratio × normal contact stiffness; 0: viscous friction only");
  }
  Needs needs() const override { return {mu_ > 0 && (gt_ > 0 || kt_ > 0)}; }
  void init(World& w) override {
    const auto& P = w.particles;
    fx_.assign(P.n, 0.0);
    fy_.assign(P.n, 0.0);
    if (mu_ > 0 && kt_ > 0) slip_.assign(P.n, 0.0);
    if (!P.has_polygons) return;
    req_.assign(P.n, 0.0);
    std::vector<Vec2> v;
    for (std::size_t p = 0; p < P.n; ++p) {
      const std::size_t nv = P.vertex_count(p);
      if (nv == 0) continue;
      if (nv > kMaxPolygonVertices)
        throw std::runtime_error("particle " + std::to_string(p) + " has " + std::to_string(nv) +
                                 " vertices; walls handle at most " + std::to_string(kMaxPolygonVertices));
      v.clear();
      for (std::size_t k = P.vertex_offset[p]; k < P.vertex_offset[p + 1]; ++k) v.push_back({P.vertex_x[k], P.vertex_y[k]});
      req_[p] = contact::equivalent_radius(polygon_geometry(v.data(), v.size()).area);
    }
    check_polygons();
  }
  Vec2 force() const override { return total_; }
  bool moving() const override { return v_.x != 0.0 || v_.y != 0.0; }
  Vec2 displacement(double t) const override { return Vec2{v_.x * t, v_.y * t}; }

  void add_forces(World& w, double t) override {
    auto& P = w.particles;
    const long n = static_cast<long>(P.n);
    double *fx = P.fx.data(), *fy = P.fy.data(), *cfx = fx_.data(), *cfy = fy_.data();
    double* tq = P.has_rotations ? P.torque.data() : nullptr;
    const RigidWall* self = this;
    const ParticleState* ps = &P;
    // Tangential history grows with the time the kernel advanced since the last
    // evaluation (ContactTable::dt: Δt inside a step, 0 otherwise), as for contacts.
    (void)t;
    const bool spring = !slip_.empty();
    const History h{contact::Law{gn_, gt_, P.has_rotations && mu_ > 0 && (gt_ > 0 || spring), spring, w.contacts.dt},
                    spring ? slip_.data() : nullptr};
    parallel_for(n, [=](long p) {
      Push f = ps->vertex_count(p) ? self->polygon_push(*ps, p, t, h) : self->disk_push(*ps, p, t, h);
      cfx[p] = f.fx;
      cfy[p] = f.fy;
      fx[p] += f.fx;
      fy[p] += f.fy;
      if (tq) tq[p] += f.moment;
    });
    Vec2 sum{0, 0};
    for (long p = 0; p < n; ++p) sum.x -= cfx[p], sum.y -= cfy[p];  // the wall gets the opposite
    total_ = sum;
  }

  double energy(const World& w, double t) const override {
    const auto& P = w.particles;
    double e = 0;
    for (std::size_t p = 0; p < P.n; ++p) {
      if (P.vertex_count(p)) {
        ConvexOverlap o;
        if (!polygon_region(P, p, t, o)) continue;
        e += contact::overlap_energy(E_, o.area, contact::overlap_length_rigid(req_[p]),
                                     contact::contact_width(o.line_length, o.area));  // as polygon_overlap
        continue;
      }
      double nx, ny, dist;
      if (!closest(P.x[p], P.y[p], t, nx, ny, dist)) continue;
      const double d = P.radius[p] - dist;
      if (d > 0) e += contact::hertz_energy(estar_, P.radius[p], d);  // R* = r
    }
    return e;
  }

 protected:
  // Normal (wall → centre) and distance of the point from the wall at time t;
  // false when the wall cannot touch it.
  virtual bool closest(double x, double y, double t, double& nx, double& ny, double& dist) const = 0;
  // Overlap of a polygon (world vertices, particle centroid (x, y)) with the wall at time t.
  virtual bool overlap(const double* wx, const double* wy, std::size_t nv, double x, double y, double t,
                       ConvexOverlap& o) const = 0;
  // Refuses polygon contact the wall cannot model (init, with polygons present).
  virtual void check_polygons() const {}
  Vec2 v_;

 private:
  struct Push {
    double fx = 0, fy = 0, moment = 0;
  };
  struct History {
    contact::Law law;  // damping, friction, and dt: the time since the previous evaluation
    double* slip;      // per particle elastic tangential displacement; null without static friction
  };

  // Force (on the particle) of the normal magnitude f0 along n at the contact
  // point with lever arm (ax, ay) from the centre, plus damping and friction
  // from the contact point's velocity relative to the wall; kn = dF_n/dδ for the
  // tangential spring k_t = kt_ratio · kn (Cundall–Strack, as in the contact laws).
  Push push(const ParticleState& P, long p, double f0, double kn, double nx, double ny, double ax, double ay,
            const History& h) const {
    contact::Velocity v = contact::relative_velocity(v_.x, v_.y, P.vx[p], P.vy[p]);
    if (P.has_rotations) contact::add_spin(v, P.omega[p], ax, ay);
    double xi = h.slip ? h.slip[p] : 0.0;
    const double kt = kt_;
    const contact::Response f =
        contact::respond(h.law, mu_, f0, [&] { return kt * kn; }, P.mass[p], nx, ny, v.x, v.y, xi);
    if (h.slip && h.law.friction) h.slip[p] = xi;
    Push r;
    r.fx = f.fx, r.fy = f.fy;
    r.moment = contact::moment(ax, ay, r.fx, r.fy);
    return r;
  }

  // Not touching: no force, and the tangential history starts afresh.
  static Push released(long p, const History& h) {
    if (h.slip) h.slip[p] = 0.0;
    return {};
  }

  Push disk_push(const ParticleState& P, long p, double t, const History& h) const {
    double nx, ny, dist;  // unit normal from the wall to the centre, and the distance
    const double r = P.radius[p];
    const double d = closest(P.x[p], P.y[p], t, nx, ny, dist) ? r - dist : 0.0;
    if (d <= 0) return released(p, h);
    const double arm = r - 0.5 * d;  // centre to contact point, along −n
    const contact::HertzContact c = contact::hertz_contact(estar_, r, d);  // R* = r against the rigid wall
    return push(P, p, c.force, c.stiffness, nx, ny, -arm * nx, -arm * ny, h);
  }

  bool polygon_region(const ParticleState& P, long p, double t, ConvexOverlap& o) const {
    double nx, ny, dist;  // bounding circle first: most particles are far from the wall
    if (closest(P.x[p], P.y[p], t, nx, ny, dist) && dist >= P.radius[p]) return false;
    const std::uint32_t k0 = P.vertex_offset[p], nv = P.vertex_offset[p + 1] - k0;
    double wx[kMaxPolygonVertices], wy[kMaxPolygonVertices];
    const double th = P.has_rotations ? P.theta[p] : 0.0, c = std::cos(th), s = std::sin(th);
    for (std::uint32_t k = 0; k < nv; ++k) {
      const double bx = P.vertex_x[k0 + k], by = P.vertex_y[k0 + k];
      wx[k] = P.x[p] + c * bx - s * by;
      wy[k] = P.y[p] + s * bx + c * by;
    }
    return overlap(wx, wy, nv, P.x[p], P.y[p], t, o);
  }

  Push polygon_push(const ParticleState& P, long p, double t, const History& h) const {
    ConvexOverlap o;
    if (!polygon_region(P, p, t, o)) return released(p, h);
    const double w = contact::contact_width(o.line_length, o.area);
    const double lc = contact::overlap_length_rigid(req_[p]);
    return push(P, p, contact::overlap_force(E_, o.area, lc), contact::overlap_stiffness(E_, w, lc), o.nx, o.ny,
                o.cx - P.x[p], o.cy - P.y[p], h);
  }

  // The tangential spring of every particle against the wall (static
  // friction) carries history; the force it last carried is reported.
  void save(CheckpointWriter& out) const override {
    out.put("slip", slip_);
    out.put("force_x", total_.x);
    out.put("force_y", total_.y);
  }
  void restore(const CheckpointReader& in) override {
    in.get("slip", slip_, static_cast<long long>(slip_.size()));
    total_ = Vec2{in.scalar<double>("force_x"), in.scalar<double>("force_y")};
  }

 private:
  double E_, nu_, gn_, mu_, gt_, kt_, estar_;
  std::vector<double> fx_, fy_, req_, slip_;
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

  // The line across the view: centred on the foot of the view's centre, as
  // long as the view's diagonal, so it spans the view wherever the line cuts it.
  std::vector<Vec2> outline(double t, const Box2& view) const override {
    const double px = p0_.x + v_.x * t, py = p0_.y + v_.y * t;
    const double cx = 0.5 * (view.lo.x + view.hi.x), cy = 0.5 * (view.lo.y + view.hi.y);
    const double dx = -n_.y, dy = n_.x;  // along the line
    const double s = (cx - px) * dx + (cy - py) * dy;
    const double fx = px + s * dx, fy = py + s * dy;
    const double half = 0.5 * std::hypot(view.hi.x - view.lo.x, view.hi.y - view.lo.y);
    return {Vec2{fx - half * dx, fy - half * dy}, Vec2{fx + half * dx, fy + half * dy}};
  }

 protected:
  bool closest(double x, double y, double t, double& nx, double& ny, double& dist) const override {
    nx = n_.x, ny = n_.y;
    dist = (x - p0_.x - v_.x * t) * n_.x + (y - p0_.y - v_.y * t) * n_.y;
    return true;
  }
  bool overlap(const double* wx, const double* wy, std::size_t nv, double, double, double t,
               ConvexOverlap& o) const override {
    return halfplane_overlap(wx, wy, nv, p0_.x + v_.x * t, p0_.y + v_.y * t, n_.x, n_.y, o);
  }

 private:
  Vec2 p0_, n_;
};

// A segment from a to b, touched from both sides and at its ends. With a
// thickness h it is the capsule of radius h/2 around the segment for disks, and
// the rectangle of width h centred on it for polygons.
class Segment final : public RigidWall {
 public:
  explicit Segment(const Params& p)
      : RigidWall(p), a_(p.vec2("a")), b_(p.vec2("b")), half_(0.5 * p.number("thickness")), where_(p.where()) {
    const double dx = b_.x - a_.x, dy = b_.y - a_.y;
    len2_ = dx * dx + dy * dy;
    if (!(len2_ > 0)) throw std::runtime_error(p.where() + ": a and b must differ");
    const double len = std::sqrt(len2_);
    lx_ = -dy / len * half_, ly_ = dx / len * half_;
  }
  static void describe(Schema& s) {
    s.vec2("a").unit("m").required().doc("first end at t = 0");
    s.vec2("b").unit("m").required().doc("second end at t = 0");
    s.number("thickness").unit("m").non_negative().fallback(0.0).doc(
        "width h: a capsule of radius h/2 for disks, a rectangle for polygons (needs h > 0)");
    describe_material(s);
  }

  std::vector<Vec2> outline(double t, const Box2&) const override {
    return {Vec2{a_.x + v_.x * t, a_.y + v_.y * t}, Vec2{b_.x + v_.x * t, b_.y + v_.y * t}};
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
    dist -= half_;
    return true;
  }
  bool overlap(const double* wx, const double* wy, std::size_t nv, double x, double y, double t,
               ConvexOverlap& o) const override {
    const double ax = a_.x + v_.x * t, ay = a_.y + v_.y * t, bx = b_.x + v_.x * t, by = b_.y + v_.y * t;
    const double rx[4] = {ax - lx_, bx - lx_, bx + lx_, ax + lx_};  // counter-clockwise
    const double ry[4] = {ay - ly_, by - ly_, by + ly_, ay + ly_};
    return convex_overlap(rx, ry, 4, wx, wy, nv, 0.5 * (ax + bx), 0.5 * (ay + by), x, y, o);
  }
  void check_polygons() const override {
    if (!(half_ > 0))
      throw std::runtime_error(where_ + ".thickness: must be > 0 when the model has polygon particles (their "
                               "contact force grows with the overlap area, and a segment without width has none)");
  }

 private:
  Vec2 a_, b_;
  double half_;
  std::string where_;
  double len2_, lx_, ly_;
};

}  // namespace
}  // namespace fracdem

using fracdem::HalfPlane;
using fracdem::Segment;
FRACDEM_BUILTIN(fracdem::family::wall, "half_plane", "1.0.0", HalfPlane,
                "rigid half-plane wall with Hertz contact, damping and friction; moves at constant velocity")
FRACDEM_BUILTIN(fracdem::family::wall, "segment", "1.0.0", Segment,
                "rigid segment wall with Hertz contact, damping and friction; moves at constant velocity")
