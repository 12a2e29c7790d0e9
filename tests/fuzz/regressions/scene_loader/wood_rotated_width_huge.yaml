# wood specimen 1e300 m wide, turned by radial_angle 90 (valid): the column range
# floor(x / W) of the node lattice is far beyond long and the cast is undefined (UBSan
# float-cast-overflow, models/wood/wood.cpp, k0 of the lattice-frame box).
fracdem: 1
model:
  type: wood
  width: 1.0e300
  height: 1.0e-3
  radial_angle: 90
  tangential_size: 30.0e-6
  cells_per_ring: 4
  radial_size: [{x: 0.0, size: 20.0e-6}, {x: 1.0, size: 38.0e-6}]
  wall_density: 1500
bonds:
  - {type: timoshenko_beam, family: radial, E: 10.0e9, b_over_a: 2.6}
  - {type: timoshenko_beam, family: tangential, E: 10.0e9, b_over_a: 2.6}
integrator: {type: velocity_verlet, dt: 6.0e-10}
stop: {max_steps: 10}
