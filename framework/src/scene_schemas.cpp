// The schemas of the kernel's own scene blocks (stop, measure, neighbors,
// gravity, checkpoint, quasi_static): validation, `fracdem plugins --describe`
// and the parameter reference come from these.

#include "scene.hpp"

namespace fracdem {

void describe_stop(Schema& s) {
  s.integer("max_steps").min(1).doc("stop after this many steps");
  s.number("max_time").unit("s").positive().doc("stop when the simulated time reaches this");
  s.boolean("broken_in_two").fallback(false).doc(
      "stop once no path of intact bonds joins the lowest and highest loading groups");
  s.number("residual_force").unit("N").positive().doc(
      "stop at static equilibrium: when the largest force or moment on a free component (damping "
      "excluded) falls to this (damped dynamic relaxation)");
  s.number("max_kinetic_energy").unit("J").positive().doc(
      "guard against an energy blow-up: the run stops with an error naming the step and the most energetic "
      "particle once the kinetic energy exceeds this (checked every 16 steps)");
  s.integer("check_every").fallback(std::int64_t{100}).min(1).doc(
      "steps between connectivity checks for broken_in_two (only steps after a break are checked)");
}

void describe_neighbors(Schema& s) {
  s.number("skin").unit("m").positive().doc(
      "Verlet skin of the contact broad phase: pairs closer than r_i + r_j + skin are candidates; the list "
      "is rebuilt when a particle has moved skin/2. Default: 0.2 times the largest radius");
}

void describe_gravity(Schema& s) {
  s.vec2("g").unit("m/s^2").required().doc("gravitational acceleration [gx, gy]: body force m g on every free particle");
}

void describe_checkpoint(Schema& s) {
  s.integer("every").min(1).required().doc(
      "steps between checkpoints (load steps in a quasi-static run), written to OUT/checkpoints/; "
      "restart with fracdem run SCENE --restart OUT/checkpoints");
  s.integer("keep").min(1).fallback(std::int64_t{2}).doc("newest checkpoints kept; older ones are removed");
}

void describe_measure(Schema& s) {
  s.string("axis").fallback(std::string("x")).choices({"x", "y"}).doc(
      "load axis: strain is the relative displacement of the two outermost loading groups along it, "
      "stress the force on the upper group over the section");
  s.string("progress").doc(
      "observables shown on the progress line, by their observables.csv names, e.g. \"strain, stress, "
      "segmentation_cracks\" (default: strain and broken bonds); an unknown name stops the run before its first step");
}

void describe_quasi_static(Schema& s) {
  // No fallback: a scene without the key resolves as it always has (byte-identical scene.resolved.yaml).
  s.string("method").choices({"steps", "one_break"}).doc(
      "steps (when absent): strain steps of strain_step, each relaxed; one_break: the exact event-driven reference for bonds linear "
      "up to breaking and no contacts: the load raised to where the most critical element breaks, re-solved and the "
      "avalanche broken at the same load, one row per event (strain_step may be left out and the relaxation keys are unused; "
      "docs/physics.md \"One break at a time\")");
  s.number("strain_step").unit("1").positive().doc(
      "strain increment of each load step: the loadings advance by the load time that raises the measured strain by "
      "this (required, except with method one_break)");
  s.number("max_strain").unit("1").positive().required().doc("stop once the strain of the next load step would pass this");
  s.number("kinetic_energy_ratio").unit("1").positive().fallback(1e-9).doc(
      "a load step is relaxed when the kinetic energy is at most this times the potential energy (and quiet_steps passed)");
  s.integer("quiet_steps").min(1).fallback(std::int64_t{100}).doc(
      "damped: a load step is relaxed only after this many steps without a new break (and at least this many steps)");
  s.integer("max_relax_steps").min(1).fallback(std::int64_t{200000}).doc(
      "steps after which a load step is recorded even if not relaxed (its 'relaxed' column is 0, with a warning)");
  s.integer("check_every").min(1).fallback(std::int64_t{10}).doc("steps between two checks of the relaxation criterion");
  // The relaxation keys have no fallback: a scene that does not name them
  // resolves (scene.resolved.yaml, checkpoints) as before they existed.
  s.string("relaxation").choices({"damped", "fire"}).doc(
      "how a load step relaxes: damped (when absent: dynamics with the scene's damping until the kinetic_energy_ratio "
      "holds) or fire (FIRE 2.0 minimisation with velocity_verlet, the scene's damping unused, bonds broken only at equilibrium, until the force residual "
      "falls below force_tolerance; docs/physics.md \"Relaxation by FIRE\")");
  s.number("force_tolerance").unit("1").positive().doc(
      "fire (when absent: 1e-6): a load step is relaxed when the largest out-of-balance force or moment on a free "
      "component (damping excluded) is at most this times the force scale: the largest axial force of an intact bond, "
      "now or at any earlier check of the run; bonds break only then, one round of the fracture criterion at a time");
  s.string("avalanche").choices({"most_critical", "all_overloaded"}).doc(
      "fire: what one round of breaks at equilibrium breaks: most_critical (when absent, where every fracture law "
      "gives critical loads, e.g. strain_rotation): the one most overloaded element, then FIRE again, as one_break "
      "breaks an avalanche; all_overloaded (when absent otherwise): every element past its threshold at once, fewer "
      "rounds (docs/physics.md \"Breaks during relaxation\")");
  s.number("fire_dt_max").unit("1").positive().doc(
      "fire (when absent: 10): largest time step, times the integrator's dt (and never past 1/omega_max)");
  s.number("fire_dt_min").unit("1").positive().doc("fire (when absent: 0.02): smallest time step, times the integrator's dt");
  s.integer("fire_n_delay").min(0).doc(
      "fire (when absent: 20): downhill steps before the time step may grow (and, from the start, before it may shrink)");
  s.number("fire_f_inc").unit("1").min(1.0).doc("fire (when absent: 1.1): growth factor of the time step");
  s.number("fire_f_dec").unit("1").positive().max(1.0).doc(
      "fire (when absent: 0.5): shrink factor of the time step after an uphill step");
  s.number("fire_alpha_start").unit("1").positive().max(1.0).doc("fire (when absent: 0.25): initial mixing coefficient alpha");
  s.number("fire_f_alpha").unit("1").positive().max(1.0).doc(
      "fire (when absent: 0.99): factor of alpha after each growth of the time step");
  s.boolean("affine").fallback(false).doc(
      "also move every free particle by the homogeneous strain increment along the axis at the start of a load step, "
      "so relaxation starts near equilibrium (for uniform stretching; not for bending)");
  // No fallback either: absent, the load step starts as it always has.
  s.string("predictor").choices({"none", "proportional"}).doc(
      "where a load step starts: none (when absent): from the last relaxed state (moved by the homogeneous "
      "increment when affine is true); proportional: every free displacement and rotation from the reference "
      "configuration scaled by the ratio of the new load to the last, the new equilibrium itself for bonds that are "
      "linear in the load, whatever broke before (the first load step follows affine; docs/physics.md \"The "
      "proportional predictor\")");
  s.list("until", [](Schema& u) {
     u.string("observable").required().doc("an observable column (kernel or analysis), e.g. segmentation_cracks");
     u.number("at_least").unit("").doc("stop once the observable reaches this value");
     u.integer("unchanged_for").min(1).doc("stop once the observable is nonzero and has not changed for this many load steps");
     u.exactly_one_of({"at_least", "unchanged_for"});
   })
      .fallback(ParamList{})
      .doc("further stop conditions, checked after every load step (saturation, full delamination)");
}

}  // namespace fracdem
