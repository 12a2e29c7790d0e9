# Small variant of scenes/lattice_tension.yaml for the end-to-end tests:
# 30 × 16 particles, pulled faster; breaks in two in a few thousand steps.
fracdem: 1
seed: 3
model: {type: triangular_lattice, nx: 30, ny: 16, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}
bonds: [{type: central_spring, k: 1.0}]
fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [-2.0e-3, 0], dofs: x}
  - {type: velocity, group: {x_above: 29.25}, v: [2.0e-3, 0], dofs: x}
damping: {type: viscous, gamma: 0.01}
output:
  - {type: csv, every: 20}
  - {type: vtk, every: 500}
stop: {broken_in_two: true, check_every: 20, max_steps: 40000}
