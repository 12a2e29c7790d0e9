#pragma once
// The contact mechanics that every contact law and every wall shares: the
// normal laws (Hertz for disks, the overlap area for polygons), the normal
// damping, Coulomb friction with tangential damping and the Cundall–Strack
// tangential spring with its slip clamp, the equivalent radii and masses and the
// stored energies. docs/physics.md, "Hertz contact of disks" (Wittel et al. Eq. 4) and
// "Overlapping polygons" (Wittel et al. Eqs. 5–6).
//
// hertz_disk, polygon_overlap and the walls half_plane and segment call these
// functions; a contact law of a new material can too. The geometry (the
// overlap δ or the overlap region, the normal n, the lever arms) stays with the
// caller; what happens at a contact once its geometry is known is here.
//
// Sign conventions, the same everywhere: n points from body i to body j (for a
// wall, from the wall to the particle); t = (−n_y, n_x); v_rel is the velocity
// of j relative to i at the contact point, v_n = v_rel · n > 0 separating,
// v_t = v_rel · t; the force F = F_n n + F_t t acts on j, −F on i.
//
// Evaluation order. Each function states the order in which it multiplies, and
// callers rely on it: a different order rounds differently, and every shipped
// scene must write the same bytes as before the three copies of this code
// (hertz_disk, polygon_overlap, walls.cpp) were merged here. Where the copies
// had drifted apart in the order of one formula, both orders are kept, side by
// side, named and documented: the pair form (hertz_force with
// hertz_tangential_stiffness, overlap_tangential_stiffness) and the rigid-wall
// form (hertz_contact, kt_ratio · overlap_stiffness); their values agree to
// rounding (tests/physics/test_contact_law.cpp).
//
// Header only, standard library only, no allocation: written for the step loop.

#include <algorithm>
#include <cmath>

namespace fracdem::contact {

inline constexpr double kPi = 3.14159265358979323846;

// ---- Equivalent quantities ----------------------------------------------------------

// m_eff = m_i m_j / (m_i + m_j), the reduced mass of the pair (against a rigid
// wall the particle's own mass).
inline double effective_mass(double mi, double mj) { return mi * mj / (mi + mj); }

// R* = r_i r_j / (r_i + r_j), the Hertz equivalent radius (1/R* = 1/r_i + 1/r_j);
// against a rigid wall R* = r (r_j → ∞).
inline double hertz_radius(double ri, double rj) { return ri * rj / (ri + rj); }

// r_eq = √(A/π), the radius of the disk of the polygon's area (docs/physics.md
// "Overlapping polygons"); a disk's own radius.
inline double equivalent_radius(double area) { return std::sqrt(area / kPi); }

// L_c of the overlap law: 1/L_c = (1/r_i + 1/r_j)/2 for the equivalent radii,
// L_c = 2 r_i r_j / (r_i + r_j).
inline double overlap_length(double req_i, double req_j) { return 2.0 * req_i * req_j / (req_i + req_j); }

// L_c against a rigid wall, the limit r_j → ∞: L_c = 2 r_eq.
inline double overlap_length_rigid(double req) { return 2.0 * req; }

// ---- Hertz normal law (Wittel et al. Eq. 4, docs/physics.md "Hertz contact of disks") ---------------

// c = (1 − ν²)/E, the compliance of one half-space; a pair of materials has
// 1/E* = c_i + c_j.
inline double hertz_compliance(double E, double nu) { return (1.0 - nu * nu) / E; }

// E* of two bodies of the same material: 1/E* = 2 (1 − ν²)/E.
inline double hertz_modulus(double E, double nu) { return E / (2.0 * (1.0 - nu * nu)); }

// E* of a particle against a rigid wall: 1/E* = (1 − ν²)/E.
inline double hertz_modulus_rigid(double E, double nu) { return E / (1.0 - nu * nu); }

// E* of two materials: 1/E* = c_i + c_j (symmetric in i and j).
inline double hertz_modulus_mixed(double ci, double cj) { return 1.0 / (ci + cj); }

// The prefactor K = (4/3) E* of F_n = K √R* δ^(3/2) ...
inline double hertz_prefactor(double estar) { return 4.0 / 3.0 * estar; }
// ... and of two materials from their compliances, K = (4/3) / (c_i + c_j).
inline double hertz_prefactor_mixed(double ci, double cj) { return (4.0 / 3.0) / (ci + cj); }

// F_n = K √R* δ^(3/2) for the overlap δ > 0, as K · √R* · δ · √δ (the pairs).
inline double hertz_force(double k4, double rstar, double d) { return k4 * std::sqrt(rstar) * d * std::sqrt(d); }

// k_t = kt_ratio · dF_n/dδ = kt_ratio · (3/2) K √(R* δ), the tangential spring
// of a pair (Cundall–Strack), as kt_ratio · 3/2 · K · √(R* δ).
inline double hertz_tangential_stiffness(double kt_ratio, double k4, double rstar, double d) {
  return kt_ratio * 1.5 * k4 * std::sqrt(rstar * d);
}

// Force and normal stiffness together, sharing the root s = √(R* δ):
// F_n = (4/3) E* s δ and dF_n/dδ = 2 E* s (the walls; their k_t is kt_ratio · k_n).
struct HertzContact {
  double force;      // F_n
  double stiffness;  // dF_n/dδ
};
inline HertzContact hertz_contact(double estar, double rstar, double d) {
  const double s = std::sqrt(rstar * d);
  return {4.0 / 3.0 * estar * s * d, 2.0 * estar * s};
}

// Stored energy (8/15) E* √R* δ^(5/2) = ∫₀^δ F_n dδ.
inline double hertz_energy(double estar, double rstar, double d) {
  return 8.0 / 15.0 * estar * std::sqrt(rstar) * d * d * std::sqrt(d);
}

// ---- Overlap-area normal law (Wittel et al. Eqs. 5–6, docs/physics.md "Overlapping polygons") ------

// F_n = E A / L_c for the overlap area A.
inline double overlap_force(double E, double area, double lc) { return E * area / lc; }

// w, the length of the contact line |P2 − P1|; √A when the boundaries do not
// cross (one body inside the other), so that the stiffness stays finite.
inline double contact_width(double line_length, double area) {
  return line_length > 0 ? line_length : std::sqrt(area);
}

// dF_n/dδ = E w / L_c, the normal stiffness of a contact line of length w
// (the walls; their k_t is kt_ratio · k_n).
inline double overlap_stiffness(double E, double w, double lc) { return E * w / lc; }

// k_t = kt_ratio · E w / L_c of a pair, as kt_ratio · E · w / L_c.
inline double overlap_tangential_stiffness(double kt_ratio, double E, double w, double lc) {
  return kt_ratio * E * w / lc;
}

// Reported elastic energy E A² / (2 L_c w): F_n is not the gradient of a
// potential for general shapes; this is the exact ∫ F_n dδ for parallel flat
// faces (A = w δ).
inline double overlap_energy(double E, double area, double lc, double w) {
  return E * area * area / (2.0 * lc * w);
}

// ---- Damping and friction, the same for every normal law --------------------------------

// F_n = max(F_el − γ_n m_eff v_n, 0): viscous normal damping, and a contact never
// pulls (docs/physics.md "Hertz contact of disks" and "Overlapping polygons").
inline double damped_normal_force(double f_elastic, double gamma_n, double meff, double vn) {
  return std::max(f_elastic - gamma_n * meff * vn, 0.0);
}

// The slip clamp of the tangential spring: ξ ← ξ + v_t Δt, then |ξ| ≤ μ F_n / k_t
// (cap = μ F_n): a sliding contact keeps the spring at the Coulomb limit. It
// divides only by k > 0. For cap ≥ 0, as every law here has (μ ≥ 0, F_n ≥ 0),
// k |ξ| > cap implies k > 0; the guard keeps a negative cap with k = 0 (where
// 0 > cap holds) from dividing by zero: the spring is released instead.
inline double advance_slip(double xi, double vt, double dt, double k, double cap) {
  double x = xi + vt * dt;
  if (k * std::fabs(x) > cap) x = k > 0 ? std::copysign(cap / k, x) : 0.0;
  return x;
}

// Coulomb friction with tangential damping, no spring (Wittel et al.'s law):
// F_t = clamp(−m_eff γ_t v_t, ±μ F_n).
inline double viscous_friction(double meff, double gamma_t, double vt, double cap) {
  return std::clamp(-meff * gamma_t * vt, -cap, cap);
}

// With the tangential spring (Cundall–Strack static friction):
// F_t = clamp(−k_t ξ − m_eff γ_t v_t, ±μ F_n), ξ after advance_slip.
inline double spring_friction(double k, double xi, double meff, double gamma_t, double vt, double cap) {
  return std::clamp(-k * xi - meff * gamma_t * vt, -cap, cap);
}

// What a law applies on top of its elastic normal force, for one evaluation.
struct Law {
  double gamma_n = 0;     // normal damping rate γ_n (1/s)
  double gamma_t = 0;     // tangential damping rate γ_t (1/s)
  bool friction = false;  // a tangential force at all: μ > 0 and (γ_t > 0 or the spring)
  bool spring = false;    // the tangential spring, with its history ξ per contact
  double dt = 0;          // time since the previous evaluation (ContactTable::dt): ξ grows by v_t dt
};

// Normal and tangential force of a contact and the force on j, F = F_n n + F_t t.
struct Response {
  double normal = 0;          // F_n ≥ 0
  double tangential = 0;      // F_t along t
  double fx = 0, fy = 0;      // F on j (on the particle, for a wall)
};

// The whole contact response once the geometry is known: the damped normal
// force, then (law.friction) Coulomb friction with the tangential damping and,
// with law.spring, the spring ξ (in: the contact's history; out: advanced and
// clamped; untouched without the spring). k_t() gives the spring stiffness; it is
// called only with the spring, so a law pays for its square root only then.
// mu is the pair's coefficient (a law mixing materials takes min(μ_i, μ_j)).
template <class TangentialStiffness>
inline Response respond(const Law& law, double mu, double f_elastic, TangentialStiffness&& k_t, double meff, double nx,
                        double ny, double vrx, double vry, double& xi) {
  Response r;
  const double vn = vrx * nx + vry * ny;  // > 0 separating
  r.normal = damped_normal_force(f_elastic, law.gamma_n, meff, vn);
  if (law.friction) {
    const double vt = -vrx * ny + vry * nx;
    const double cap = mu * r.normal;
    if (law.spring) {
      const double k = k_t();
      xi = advance_slip(xi, vt, law.dt, k, cap);
      r.tangential = spring_friction(k, xi, meff, law.gamma_t, vt, cap);
    } else {
      r.tangential = viscous_friction(meff, law.gamma_t, vt, cap);
    }
  }
  r.fx = r.normal * nx - r.tangential * ny;
  r.fy = r.normal * ny + r.tangential * nx;
  return r;
}

// ---- Kinematics -------------------------------------------------------------------------

// Velocity of j relative to i at the contact point, rotations included:
// v_rel = (v_j + ω_j × a_j) − (v_i + ω_i × a_i), a the lever arms from the
// centres to the contact point, ω × a = (−ω a_y, ω a_x).
struct Velocity {
  double x, y;
};
inline Velocity relative_velocity(double vxi, double vyi, double vxj, double vyj) { return {vxj - vxi, vyj - vyi}; }
inline Velocity relative_velocity(double vxi, double vyi, double omi, double aix, double aiy, double vxj, double vyj,
                                  double omj, double ajx, double ajy) {
  Velocity v{vxj - vxi, vyj - vyi};
  v.x += -omj * ajy + omi * aiy;
  v.y += omj * ajx - omi * aix;
  return v;
}

// Against a partner that does not turn (a wall): adds the particle's ω × a to
// v_rel = v − v_wall.
inline void add_spin(Velocity& v, double om, double ax, double ay) {
  v.x += -om * ay;
  v.y += om * ax;
}

// Moment a × F of the force F applied at lever arm a about the body's centre.
inline double moment(double ax, double ay, double fx, double fy) { return ax * fy - ay * fx; }

}  // namespace fracdem::contact
