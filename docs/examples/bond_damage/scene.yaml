# A 30 x 16 spring lattice with Weibull strengths pulled apart until it breaks
# in two; observables.csv gets the columns bond_damage and bond_max_strain
# (tests/install runs this against an installed fracdem).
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
analyses: [{type: bond_damage}]
output: [{type: csv, every: 100}]
stop: {broken_in_two: true, check_every: 20, max_steps: 40000}
