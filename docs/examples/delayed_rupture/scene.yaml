# Creep rupture of a 30 x 16 spring lattice under a constant load: its left end
# held, its right end pulled by a force ramped up over ten time units and then
# kept. Bonds whose (Weibull) threshold ε_c lies below their strain accumulate
# damage and break after a delay, their load passes to the survivors, damage
# accelerates, and the lattice breaks in two at step 2085 (t ≈ 210 ≈ 10 τ). At
# F = 0.18 and below the damage arrests after about 100 breaks: every surviving
# bond's threshold lies above its strain (the bundle's creep limit).
# tests/install runs this against an installed fracdem.
fracdem: 1
seed: 3
model: {type: triangular_lattice, nx: 30, ny: 16, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}
bonds: [{type: central_spring, k: 1.0}]
fracture: [{type: delayed_rupture, eps_c: {weibull: {scale: 0.015, shape: 4}}, tau: 20.0}]
integrator: {type: velocity_verlet, dt: 0.1}
loading:
  - {type: velocity, group: {x_below: 0.25}, v: [0, 0], dofs: x}
  - {type: force, group: {x_above: 29.25}, F: [0.2, 0], ramp_time: 10}
damping: {type: viscous, gamma: 0.05}
output: [{type: csv, every: 100}]
stop: {broken_in_two: true, check_every: 20, max_steps: 20000}
