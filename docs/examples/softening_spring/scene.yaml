# The softening spring on a 30 x 16 triangular lattice pulled apart at its ends
# (tests/install runs this against an installed fracdem).
fracdem: 1
seed: 3
model: {type: triangular_lattice, nx: 30, ny: 16, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}
bonds: [{type: softening_spring, k: 1.0, eps_peak: 0.01, eps_fail: 0.03}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [-2.0e-3, 0], dofs: x}
  - {type: velocity, group: {x_above: 29.25}, v: [2.0e-3, 0], dofs: x}
damping: {type: viscous, gamma: 0.01}
output:
  - {type: csv, every: 100}
stop: {broken_in_two: true, check_every: 20, max_steps: 40000}
