# Disks settling under gravity in a U-shaped box of clamped container disks,
# touching through the linear spring-dashpot (tests/install runs it against an
# installed fracdem). Units SI per unit thickness; disk masses 0.096 to 0.2 kg,
# k_n = 1e5 N/m: ω0 Δt ≤ 0.015; restitution e = 0.45 (ζ = 0.3, clamped dashpot).
fracdem: 1
seed: 11
model: {type: random_disks, nx: 8, ny: 6, spacing: 0.01, r_min: 0.0035, r_max: 0.005, density: 2500,
        jitter: 0.8, walls: true, wall_spacing: 1.0}
contacts: [{type: linear_dashpot, k_n: 1.0e5, zeta: 0.3}]
neighbors: {skin: 1.0e-3}
gravity: {g: [0, -9.81]}
integrator: {type: velocity_verlet, dt: 1.0e-5}
loading:
  - {type: velocity, group: {x_below: 0}, v: [0, 0]}
  - {type: velocity, group: {x_above: 0.08}, v: [0, 0]}
  - {type: velocity, group: {y_below: 0}, v: [0, 0]}
output: [{type: csv, every: 1000}]
stop: {max_time: 0.1}
