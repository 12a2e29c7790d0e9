#pragma once
// The time the loadings and walls see: the clock in a dynamic run, the load
// time of the current load step in a quasi-static one (frozen while it relaxes).

#include "fracdem/world.hpp"

namespace fracdem {

struct LoadClock {
  const World* world = nullptr;
  bool quasi_static = false;
  double load_time = 0;  // quasi-static: the load time of the current load step
  double now() const { return quasi_static ? load_time : world->time; }
};

}  // namespace fracdem
