// The guards of a run (docs/reliability.md): the time step against the
// scene's highest natural frequency before the first step, and the state's
// health during the run (non-finite values, energy blow-up, runaway motion),
// each failure named by step and particle.

#include "health.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fracdem/errors.hpp"
#include "fracdem/parallel.hpp"

namespace fracdem {

HealthChecks::HealthChecks(const Scene& scene, World& world, const Integrator& integrator)
    : scene_(scene), world_(world), integrator_(integrator) {}

double HealthChecks::critical_dt() const {
  return mode_.omega_max > 0 ? integrator_.stability_limit() / mode_.omega_max : HUGE_VAL;
}

std::string HealthChecks::describe_mode(const char* what) const {
  const std::size_t p = mode_.particle;
  std::ostringstream os;
  os << what << " " << critical_dt() << " = " << integrator_.stability_limit() << " / omega_max ("
     << scene_.integrator().type << "), omega_max = " << mode_.omega_max << " rad/s, a mode largest at particle " << p
     << (mode_.rotation ? " (rotation)" : "") << " at (" << mode_.x << ", " << mode_.y << ")";
  return os.str();
}

// The scene's highest frequency against the integrator's stability limit L
// (docs/physics.md "Critical time step"): a warning when ω_max Δt > 1, where the
// fastest mode gets fewer than 2π ≈ 6 steps per period and is badly resolved
// by any scheme; a stronger one within 10 % of L; the strongest past L, where
// the run cannot stay stable.
void HealthChecks::check_time_step(const std::function<void()>& compute_forces) {
  mode_ = estimate_highest_frequency(world_, compute_forces, 40, world_.seed);
  warnings_.clear();
  if (!(mode_.omega_max > 0)) return;
  const double wdt = mode_.omega_max * world_.dt, limit = integrator_.stability_limit();
  const double wmax = mode_.omega_max * integrator_.max_dt();
  if (integrator_.max_dt() > world_.dt && wmax > limit) {
    // An error estimate is small near equilibrium (a relaxing load step, a
    // settled pile): the step grows to dt_max there and the run oscillates at
    // the stability limit instead of coming to rest.
    std::ostringstream os;
    const Location& at = scene_.integrator().where;
    os << at.file << ":" << at.line << ":" << at.column << ": warning: the largest step " << integrator_.max_dt()
       << " of " << scene_.integrator().type << " gives omega_max dt = " << wmax << ", beyond its stability limit "
       << limit << ": near equilibrium, where the error estimate is small, the step grows past it and the motion "
       << "never comes to rest. " << describe_mode("Critical time step")
       << ". Set integrator.dt_max below the critical step.";
    warnings_.push_back(os.str());
  }
  if (wdt <= std::min(1.0, 0.9 * limit)) return;
  std::ostringstream os;
  const Location& at = scene_.integrator().where;
  os << at.file << ":" << at.line << ":" << at.column << ": warning: integrator.dt = " << world_.dt
     << " gives omega_max dt = " << wdt;
  if (wdt > limit)
    os << ", beyond the stability limit " << limit << " of " << scene_.integrator().type << ": the run will blow up. ";
  else if (wdt > 0.9 * limit)
    os << ", within 10 % of the stability limit " << limit << " of " << scene_.integrator().type
       << ": the run may blow up as contacts stiffen. ";
  else
    os << " > 1: the fastest mode is resolved by fewer than 6 steps per period. ";
  os << describe_mode("Critical time step") << ". Reduce integrator.dt (to 0.2 of the critical step for accuracy).";
  warnings_.push_back(os.str());
}

void HealthChecks::check_state() const {
  const auto& P = world_.particles;
  const long n = static_cast<long>(P.n);
  // Each check is first a count on the team (order-free); only when it finds
  // something does the serial loop below look for the first particle to name.
  const double *x = P.x.data(), *y = P.y.data(), *vx = P.vx.data(), *vy = P.vy.data(), *fx = P.fx.data(),
               *fy = P.fy.data();
  const double *th = P.has_rotations ? P.theta.data() : nullptr, *om = P.has_rotations ? P.omega.data() : nullptr,
               *tq = P.has_rotations ? P.torque.data() : nullptr;
  const long non_finite = parallel_count(n, [=](long p) -> long {
    bool ok = std::isfinite(x[p]) & std::isfinite(y[p]) & std::isfinite(vx[p]) & std::isfinite(vy[p]) &
              std::isfinite(fx[p]) & std::isfinite(fy[p]);
    if (th) ok &= std::isfinite(th[p]) & std::isfinite(om[p]) & std::isfinite(tq[p]);
    return !ok;
  });
  for (std::size_t p = 0; non_finite > 0 && p < P.n; ++p) {
    const bool rot_bad = P.has_rotations && (!std::isfinite(P.theta[p]) || !std::isfinite(P.omega[p]) ||
                                             !std::isfinite(P.torque[p]));
    if (!std::isfinite(P.x[p]) || !std::isfinite(P.y[p]) || !std::isfinite(P.vx[p]) || !std::isfinite(P.vy[p]) ||
        !std::isfinite(P.fx[p]) || !std::isfinite(P.fy[p]) || rot_bad) {
      std::ostringstream os;
      os << "the state became non-finite at step " << world_.step << " (t = " << world_.time << "): particle " << p
         << " has position (" << P.x[p] << ", " << P.y[p] << "), velocity (" << P.vx[p] << ", " << P.vy[p]
         << "), force (" << P.fx[p] << ", " << P.fy[p] << ")";
      if (P.has_rotations)
        os << ", rotation " << P.theta[p] << ", angular velocity " << P.omega[p] << ", moment " << P.torque[p];
      os << ". Likely cause: the time step " << world_.dt << " is too large; "
         << describe_mode("critical time step at the start") << " (reduce integrator.dt)";
      throw InstabilityError(os.str());
    }
  }
  // Energy blow-up beyond the scene's threshold (stop.max_kinetic_energy).
  if (scene_.stop.has("max_kinetic_energy")) {
    const double limit = scene_.stop.number("max_kinetic_energy");
    const double* m = P.mass.data();
    const double* I = P.has_rotations ? P.inertia.data() : nullptr;
    auto energy_of = [=](long p) {
      double ep = 0.5 * m[p] * (vx[p] * vx[p] + vy[p] * vy[p]);
      if (I) ep += 0.5 * I[p] * om[p] * om[p];
      return ep;
    };
    const double e = parallel_sum(n, energy_of);
    if (e > limit) {
      double top = -1;
      std::size_t who = 0;
      for (long p = 0; p < n; ++p)
        if (const double ep = energy_of(p); ep > top) top = ep, who = static_cast<std::size_t>(p);
      std::ostringstream os;
      os << "the kinetic energy " << e << " passed stop.max_kinetic_energy = " << limit << " at step " << world_.step
         << " (t = " << world_.time << "); the most energetic particle is " << who << " at (" << P.x[who] << ", "
         << P.y[who] << ") with " << top << ". Likely cause: an instability; "
         << describe_mode("critical time step at the start") << " (reduce integrator.dt), or loads doing more work "
         << "than the threshold allows";
      throw InstabilityError(os.str());
    }
  }
  // Runaway: a free particle moving more than half its radius in one step has
  // left any stable, resolved motion (a contact would jump from apart to deep
  // overlap); stop before the numbers turn into NaN.
  const double dt = world_.dt;
  const double *r = P.radius.data(), *imx = P.inv_mass_x.data(), *imy = P.inv_mass_y.data();
  const long running = parallel_count(n, [=](long p) -> long {
    if (!(r[p] > 0)) return 0;
    const double sx = imx[p] != 0 ? vx[p] : 0.0, sy = imy[p] != 0 ? vy[p] : 0.0;
    return std::sqrt(sx * sx + sy * sy) * dt > 0.5 * r[p];
  });
  for (std::size_t p = 0; running > 0 && p < P.n; ++p) {
    if (!(P.radius[p] > 0)) continue;
    const double sx = P.inv_mass_x[p] != 0 ? P.vx[p] : 0.0, sy = P.inv_mass_y[p] != 0 ? P.vy[p] : 0.0;
    const double per_step = std::sqrt(sx * sx + sy * sy) * dt;
    if (per_step > 0.5 * P.radius[p]) {
      std::ostringstream os;
      os << "the motion ran away at step " << world_.step << " (t = " << world_.time << "): particle " << p
         << " at (" << P.x[p] << ", " << P.y[p] << ") moves " << per_step / P.radius[p]
         << " of its radius per step (speed " << std::sqrt(sx * sx + sy * sy) << ", dt " << dt
         << "). Likely cause: an instability; " << describe_mode("critical time step at the start")
         << " (reduce integrator.dt), or a loading or initial velocity far faster than intended";
      throw InstabilityError(os.str());
    }
  }
}

}  // namespace fracdem
