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

  // Convex polygon shapes (docs/physics.md "Polygon particles"); empty unless has_polygons.
  // Particle p's vertices are vertex_x/y[vertex_offset[p] .. vertex_offset[p+1]),
  // counter-clockwise, in body coordinates: relative to the centroid (x, y), so a
  // world vertex is (x, y) + R(θ) v. A particle with no vertices is a disk. For
  // a polygon, radius is the circumradius about the centroid (the broad phase's
  // bounding circle) and mass and inertia come from the geometry (fracdem/polygon.hpp).
  bool has_polygons = false;
  std::vector<std::uint32_t> vertex_offset;
  std::vector<double> vertex_x, vertex_y;
  std::size_t vertex_count(std::size_t p) const {
    return has_polygons ? vertex_offset[p + 1] - vertex_offset[p] : 0;
  }

  void resize(std::size_t count) {
    n = count;
    for (auto* c : {&x, &y, &x0, &y0, &vx, &vy, &fx, &fy, &mass, &inv_mass_x,
                    &inv_mass_y, &radius})
      c->assign(count, 0.0);
    group.assign(count, 0);
    if (has_rotations) enable_rotations();
    if (has_polygons) vertex_offset.assign(count + 1, 0);
  }

  void enable_rotations() {
    has_rotations = true;
    for (auto* c : {&theta, &theta0, &omega, &torque, &inertia, &inv_inertia})
      c->resize(n, 0.0);
  }
};

}  // namespace fracdem
