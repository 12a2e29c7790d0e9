#pragma once
// The exact quasi-static driver `quasi_static: {method: one_break}`
// (docs/physics.md "One break at a time", docs/scene-format.md
// "quasi_static"): for each event the linear solution per unit load, the load
// factor at which the most critical intact element reaches its threshold
// (FractureLaw::critical_load), the state put there, that element broken, the
// solution at the same load re-solved and the most overloaded element broken,
// one at a time, until none is past its threshold (the avalanche); one
// observation per event. The step counter counts events; the quasi-static
// driver's state holds the event count (load_step) and the solves of the last
// event (relax_steps), so checkpoints and the observables are the same.

#include <memory>
#include <string>

#include "critical_element.hpp"
#include "driver_context.hpp"
#include "forces.hpp"
#include "linear_statics.hpp"
#include "load_clock.hpp"
#include "measurement.hpp"
#include "quasi_static.hpp"

namespace fracdem {

// Refuses, as a BuildError at the quasi_static block naming the part and why,
// a scene whose statics one_break cannot solve exactly: contacts, walls,
// gravity, polygons, forces applied by loadings, a prescribed motion that is
// not linear in the load time, a bond law without linear_stiffness or with
// history, a prestressed bond, and (need_fracture) a missing fracture law or
// one without critical_load.
void check_linear_statics(const Scene& scene, World& world, const PluginSet& plugins, bool need_fracture);

class OneBreakDriver {
 public:
  OneBreakDriver(const Scene& scene, World& world, PluginSet& plugins, const Measurement& measure,
                 ForceEvaluator& forces, LoadClock& clock, QuasiStaticDriver& qs);
  ~OneBreakDriver();

  // After QuasiStaticDriver::setup (which checks the loadings and finds the
  // load time per strain step): the refusals above, before any step.
  void setup();
  void run(DriverContext& c);

 private:
  using Critical = CriticalElement;
  Critical most_critical(const LinearStatics::Solution& s) const;
  void go_to(const LinearStatics::Solution& s, double lambda);
  void break_element(const Critical& e);

  const Scene& scene_;
  World& world_;
  PluginSet& plugins_;
  const Measurement& measure_;
  ForceEvaluator& forces_;
  LoadClock& clock_;
  QuasiStaticDriver& qs_;
  double time_per_strain_ = 0;  // load time per unit of applied strain (λ)
  std::unique_ptr<LinearStatics> statics_;
};

}  // namespace fracdem
