#pragma once
// The quasi-static driver (docs/scene-format.md "quasi_static"): apply a
// strain increment (and predict the new state: affine, proportional), relax
// with the scene's damping until the kinetic energy is a small fraction of the
// potential energy and nothing broke for quiet_steps, or by FIRE until the
// force residual holds and a round of the fracture criterion breaks nothing;
// record, repeat; stop at max_strain, at broken_in_two or at an `until`
// condition (saturation, full delamination). The loadings and walls see a load
// clock that advances by one increment per load step and stands still while
// the system relaxes; the prescribed components are held at rest meanwhile, so
// the kinetic energy that decides relaxation is the free particles' own.

#include <cstdint>
#include <string>
#include <vector>

#include "driver_context.hpp"
#include "fire.hpp"
#include "forces.hpp"
#include "load_clock.hpp"
#include "measurement.hpp"
#include "pipeline.hpp"
#include "stability.hpp"

namespace fracdem {

// quasi_static.method is one_break (absent: steps).
bool steps_by_one_break(const Params& quasi_static);

class QuasiStaticDriver {
 public:
  QuasiStaticDriver(const Scene& scene, World& world, PluginSet& plugins, const Measurement& measure,
                    const ForceEvaluator& forces, LoadClock& clock);

  // Checks that the scene can be stepped quasi-statically and finds the load
  // time per strain step; BuildError at the quasi_static block otherwise.
  // `observables`: every column a run will have (the until conditions name them).
  void setup(const std::vector<std::string>& observables);
  // Zero velocity of every prescribed component (held while relaxing).
  void hold_prescribed();
  void run(DriverContext& c);

  double load_time_per_step() const { return load_time_per_step_; }  // 0 under one_break (no strain_step)
  double load_time_per_strain() const { return load_time_per_strain_; }
  // The reason an `until` condition stops the run after this row, or "".
  // `rows` names what a row is in the message ("load steps", "events").
  std::string until_reached(const Observables& o, const char* rows = "load steps");

  // The driver's memory between steps (checkpointed; the load time is the clock's).
  struct State {
    std::int64_t load_step = 0, relax_steps = 0;
    bool relaxed = true;
    std::int64_t unrelaxed_steps = 0;  // load steps recorded before relaxing
    std::vector<std::vector<double>> until_history;
    bool in_relax = false;  // a relaxation under way (a checkpoint mid-relaxation resumes it)
    std::size_t relax_breaks = 0;
    std::int64_t relax_since_break = 0;
    FireState fire;  // relaxation: fire
  } state;

  bool fire() const { return fire_; }
  bool proportional() const { return proportional_; }  // predictor: proportional
  // The scene's highest natural frequency (health.cpp), measured before the
  // first step: FIRE's time step stays below 1/ω_max.
  void set_mode(const ModeEstimate* mode) { mode_ = mode; }

 private:
  double strain_per_load_time();
  void affine_increment(double from_strain, double to_strain);
  void proportional_increment(double ratio);
  bool relax(DriverContext& c);
  bool relaxed_now();
  void restart_fire();
  std::size_t break_at_equilibrium(Pipeline& pipeline);
  double force_scale();

  const Scene& scene_;
  World& world_;
  PluginSet& plugins_;
  const Measurement& measure_;
  const ForceEvaluator& forces_;
  LoadClock& clock_;
  double load_time_per_step_ = 0;  // load time that raises the strain by strain_step
  double load_time_per_strain_ = 0;  // load time per unit strain
  bool fire_ = false;              // relaxation: fire (else damped dynamics)
  bool proportional_ = false;      // predictor: proportional
  bool most_critical_ = false;     // FIRE breaks one element per round: every fracture law gives critical loads
  FireParams fire_params_;
  double fire_tolerance_ = 0, dt0_ = 0;
  const ModeEstimate* mode_ = nullptr;
};

}  // namespace fracdem
