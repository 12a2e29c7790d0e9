# A 20 x 10 spring lattice on a shaker table: its bottom row shaken sideways at
# about its first shear frequency, damped, for 2000 steps (tests/install runs
# this against an installed fracdem).
fracdem: 1
model: {type: triangular_lattice, nx: 20, ny: 10, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}
bonds: [{type: central_spring, k: 1.0}]
integrator: {type: velocity_verlet, dt: 0.05}
damping: {type: viscous, gamma: 0.02}
loading: [{type: harmonic_shaking, group: {y_below: 0.25}, amplitude: [0.1, 0], frequency: 0.02, dofs: xy}]
output: [{type: csv, every: 50}]
stop: {max_steps: 2000}
