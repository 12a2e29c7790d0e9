# resource limit (fuzzing, not replayed): random_disks nx: 1e7: a malloc of 4 GB
# About 3 000 polydisperse glass-like disks (radius 3.5 to 5 mm) released from a
# jittered grid settle under gravity in a U-shaped box of clamped container disks.
# Hertz contact with normal damping and Coulomb friction; no bonds.
# Units: SI, per unit thickness (plane model). One core: about 11 s, 100 000 steps;
# the kinetic energy peaks at 139 J (t = 0.12 s) and is 2.3e-3 J at t = 1 s.
fracdem: 1
seed: 2024

model:
  type: random_disks
  nx: 1e7                  # sites per row: the box is 60 × 0.01 = 0.6 m wide inside
  ny: 50                  # rows: 0.5 m of loose disks at the start
  spacing: 0.01
  r_min: 0.0035
  r_max: 0.005            # = spacing/2: no initial overlap
  density: 2500           # mass = density π r²
  jitter: 0.8             # fraction of each site's free room
  walls: true             # container disks of radius r_max at x < 0, x > 0.6, y < 0
  wall_height: 0.5
  wall_spacing: 1.0       # container disks just touch: no force between them, so
                          # potential_energy is the grains' own contact energy

contacts:
  - type: hertz_disk
    E: 1.0e10
    nu: 0.3
    gamma_n: 4000         # restitution 0.34 to 0.51 for impacts at 0.2 to 3 m/s
    mu: 0.5
    gamma_t: 4000

neighbors: {skin: 1.0e-3}
gravity: {g: [0, -9.81]}

integrator:
  type: velocity_verlet
  dt: 1.0e-5              # about 0.1 / ω of the stiffest contact at impact

loading:                  # clamp the container (x, y and rotation)
  - {type: velocity, group: {x_below: 0}, v: [0, 0], dofs: xyt}      # left column
  - {type: velocity, group: {x_above: 0.6}, v: [0, 0], dofs: xyt}    # right column
  - {type: velocity, group: {y_below: 0}, v: [0, 0], dofs: xyt}      # bottom row

output:
  - {type: csv, every: 1000}
  - {type: vtk, every: 5000, bonds: false}   # no bonds in this scene

stop:
  max_time: 1.0
