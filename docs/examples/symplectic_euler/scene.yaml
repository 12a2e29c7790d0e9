# A cantilever of 10 x 3 nodes joined by thick beams, clamped at its left end,
# bent by a force ramped up at its right end, and integrated by symplectic
# Euler with light damping until it rests (static equilibrium after about 4300
# steps). tests/install runs this against an installed fracdem.
fracdem: 1
model: {type: square_lattice, nx: 10, ny: 3, spacing: 1.0, density: 1.0}
bonds: [{type: timoshenko_beam, E: 100.0, width: 1.0}]
integrator: {type: symplectic_euler, dt: 0.01}
damping: {type: viscous, gamma: 0.2}
loading:
  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}
  - {type: force, group: {x_above: 8.5}, F: [0, -0.01], ramp_time: 5}
output: [{type: csv, every: 200}]
stop: {residual_force: 1.0e-6, max_steps: 20000}
