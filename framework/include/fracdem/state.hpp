#pragma once
// Particle state of a plane (2D) system as structure of arrays.
// Nothing per particle is a heap object; every column is one contiguous vector.
// Rotational columns exist only when some plugin in the scene needs them.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fracdem {

struct ParticleState {
  std::size_t n = 0;

  std::vector<double> x, y;    // current position
  std::vector<double> x0, y0;  // reference position (displacement = x - x0)
  std::vector<double> vx, vy;  // velocity
  std::vector<double> fx, fy;  // total force of the current evaluation
  std::vector<double> mass;
  // Inverse mass per component. A component whose motion a loading prescribes
  // has 0 here, so every integrator leaves its acceleration at zero and the
  // loading alone decides its position and velocity.
  std::vector<double> inv_mass_x, inv_mass_y;
  std::vector<double> radius;
  std::vector<std::uint32_t> group;  // bit flags set by the generator

  // Rotational degrees of freedom (about z); empty unless has_rotations.
  bool has_rotations = false;
  std::vector<double> theta, theta0, omega, torque, inertia, inv_inertia;

  void resize(std::size_t count) {
    n = count;
    for (auto* c : {&x, &y, &x0, &y0, &vx, &vy, &fx, &fy, &mass, &inv_mass_x,
                    &inv_mass_y, &radius})
      c->assign(count, 0.0);
    group.assign(count, 0);
    if (has_rotations) enable_rotations();
  }

  void enable_rotations() {
    has_rotations = true;
    for (auto* c : {&theta, &theta0, &omega, &torque, &inertia, &inv_inertia})
      c->resize(n, 0.0);
  }
};

}  // namespace fracdem
