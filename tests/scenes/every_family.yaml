# One block of every plugin family (fracdem/families.hpp), for tests/scenes/test_family_table.cpp:
# a small HPFRCC specimen with beams and a fibre, contacts, a floor, damping, an analysis.
fracdem: 1
seed: 1
model:
  type: hpfrcc
  nx: 8
  ny: 4
  spacing: 1.0
  disorder: 0.5
  density: 1.0
  fiber_width: 0.1
  fibers:
    - {from: [2.5, 1.5], to: [5.5, 1.5], inclination: 0}
bonds:
  - {type: timoshenko_beam, family: matrix, E: 40.0, b_over_a: 2}
  - {type: fiber_pullout, family: fiber, E: 200.0, cell_size: 1.0, debond_strain: 0.02, force_ratio: 0.5, hook_slip: 0.1}
fracture:
  - {type: strain_rotation, family: matrix, eps_max: 0.02, theta_max: 0.05}
contacts: [{type: hertz_disk, E: 100.0, nu: 0.3}]
walls: [{type: half_plane, point: [0, -2], normal: [0, 1], E: 100.0, nu: 0.3}]
loading:
  - {type: velocity, group: {x_below: 4.0}, v: [0, 0], dofs: xyt}
  - {type: velocity, group: {x_above: 4.0}, v: [1.0, 0], dofs: xyt}
damping: {type: viscous, gamma: 0.1}
analyses: [{type: hpfrcc, axis: x, join_distance: 1.5}]
integrator: {type: velocity_verlet, dt: 0.01}
output: [{type: csv, every: 10}]
checkpoint: {every: 10}
stop: {max_steps: 30}
