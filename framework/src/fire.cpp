#include "fire.hpp"

#include <algorithm>
#include <cmath>

namespace fracdem {

// The keys have no schema fallback (scene_schemas.cpp): absent, FIRE 2.0's values.
FireParams FireParams::from(const Params& q) {
  FireParams p;
  auto number = [&q](const char* key, double& v) {
    if (q.has(key)) v = q.number(key);
  };
  number("fire_dt_max", p.dt_max);
  number("fire_dt_min", p.dt_min);
  if (q.has("fire_n_delay")) p.n_delay = q.integer("fire_n_delay");
  number("fire_f_inc", p.f_inc);
  number("fire_f_dec", p.f_dec);
  number("fire_alpha_start", p.alpha_start);
  number("fire_f_alpha", p.f_alpha);
  return p;
}

bool relaxes_by_fire(const Params& q) { return q.has("relaxation") && q.string("relaxation") == "fire"; }

void fire_start(FireState& s, const FireParams& p, double dt0) {
  s.dt = dt0;
  s.alpha = p.alpha_start;
  s.positive = 0;
  s.steps = 0;  // peak_force is the run's: kept
}

// Serial sums in particle order: the same for any thread count. One pass over
// the particles, cheap against the step's bond loop.
void fire_after_step(World& w, FireState& s, const FireParams& p, double dt0) {
  auto& P = w.particles;
  const bool rot = P.has_rotations;
  double power = 0, vv = 0, ff = 0, ww = 0, tt = 0;
  for (std::size_t k = 0; k < P.n; ++k) {
    if (P.inv_mass_x[k] != 0.0) power += P.fx[k] * P.vx[k], vv += P.vx[k] * P.vx[k], ff += P.fx[k] * P.fx[k];
    if (P.inv_mass_y[k] != 0.0) power += P.fy[k] * P.vy[k], vv += P.vy[k] * P.vy[k], ff += P.fy[k] * P.fy[k];
    if (rot && P.inv_inertia[k] != 0.0)
      power += P.torque[k] * P.omega[k], ww += P.omega[k] * P.omega[k], tt += P.torque[k] * P.torque[k];
  }
  ++s.steps;
  if (power > 0) {
    // Mix: v <- (1 - α) v + α |v| F/|F|, for translations and rotations apart.
    const double cv = ff > 0 ? s.alpha * std::sqrt(vv / ff) : 0.0, cw = tt > 0 ? s.alpha * std::sqrt(ww / tt) : 0.0;
    const double keep = 1.0 - s.alpha;
    for (std::size_t k = 0; k < P.n; ++k) {
      if (P.inv_mass_x[k] != 0.0) P.vx[k] = keep * P.vx[k] + cv * P.fx[k];
      if (P.inv_mass_y[k] != 0.0) P.vy[k] = keep * P.vy[k] + cv * P.fy[k];
      if (rot && P.inv_inertia[k] != 0.0) P.omega[k] = keep * P.omega[k] + cw * P.torque[k];
    }
    if (++s.positive > p.n_delay) {
      double top = p.dt_max * dt0;
      if (p.dt_cap > 0) top = std::min(top, std::max(p.dt_cap, dt0));  // never below the scene's own Δt
      s.dt = std::min(s.dt * p.f_inc, top);
      s.alpha *= p.f_alpha;
    }
    return;
  }
  // Uphill: back half a step, stop, and (after the initial delay) slow down.
  s.positive = 0;
  const double back = 0.5 * s.dt;
  for (std::size_t k = 0; k < P.n; ++k) {
    if (P.inv_mass_x[k] != 0.0) P.x[k] -= back * P.vx[k], P.vx[k] = 0.0;
    if (P.inv_mass_y[k] != 0.0) P.y[k] -= back * P.vy[k], P.vy[k] = 0.0;
    if (rot && P.inv_inertia[k] != 0.0) P.theta[k] -= back * P.omega[k], P.omega[k] = 0.0;
  }
  if (s.steps > p.n_delay) {
    s.dt = std::max(s.dt * p.f_dec, p.dt_min * dt0);
    s.alpha = p.alpha_start;
  }
}

}  // namespace fracdem
