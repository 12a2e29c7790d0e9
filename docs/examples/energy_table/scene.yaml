# A free, undamped 20 x 10 spring lattice whose right half starts moving (an
# initial velocity), for 5000 steps: energies.csv shows kinetic and potential
# energy trading places at a constant total (tests/install runs this against
# an installed fracdem).
fracdem: 1
model: {type: triangular_lattice, nx: 20, ny: 10, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}
bonds: [{type: central_spring, k: 1.0}]
integrator: {type: velocity_verlet, dt: 0.02}
loading: [{type: initial_velocity, group: {x_above: 9.5}, v: [0.01, 0.005]}]
output: [{type: energy_table, every: 100}]
stop: {max_steps: 5000}
