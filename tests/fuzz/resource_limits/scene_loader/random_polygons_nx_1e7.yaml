# resource limit (fuzzing, not replayed): random_polygons nx: 1e7: a timeout
# About 600 Voronoi-like random convex polygons (cells of jittered sites, 1 cm,
# shrunk to 90 %) released from their tiling settle under gravity in a box of
# three rigid half-planes. Overlap-area contact (Wittel et al. Eqs. 5-6, docs/physics.md
# "Overlapping polygons") with normal damping and Coulomb friction with a
# tangential spring, so the pile comes to rest instead of creeping. No bonds.
# Units: SI, per unit thickness (plane model).
fracdem: 1
seed: 2025

model:
  type: random_polygons
  nx: 1e7                  # sites per row: the box is 30 × 0.01 = 0.3 m wide
  ny: 20                  # rows: 0.2 m of loose polygons at the start
  spacing: 0.01
  density: 2500           # mass = density × area (unit thickness)
  jitter: 0.8             # sites uniform in 80 % of their cell (Wittel et al.'s a/L_c)
  shrink: 0.9             # each cell scaled to 90 % about its centroid: no initial overlap

contacts:
  - type: polygon_overlap
    E: 1.0e7              # F_n = E A / L_c
    gamma_n: 2000         # about 0.15 of critical damping for the stiffest contact
    mu: 0.5
    gamma_t: 2000
    kt_ratio: 0.5         # static friction: tangential spring, half the normal stiffness

walls:                    # floor and side walls, same material
  - {type: half_plane, point: [0, 0], normal: [0, 1], E: 1.0e7, nu: 0, gamma_n: 2000, mu: 0.5, gamma_t: 2000, kt_ratio: 0.5}
  - {type: half_plane, point: [0, 0], normal: [1, 0], E: 1.0e7, nu: 0, gamma_n: 2000, mu: 0.5, gamma_t: 2000, kt_ratio: 0.5}
  - {type: half_plane, point: [0.3, 0], normal: [-1, 0], E: 1.0e7, nu: 0, gamma_n: 2000, mu: 0.5, gamma_t: 2000, kt_ratio: 0.5}

neighbors: {skin: 5.0e-4}
gravity: {g: [0, -9.81]}

integrator:
  type: velocity_verlet
  dt: 1.0e-5              # about 0.1 / ω of the stiffest contact

output:
  - {type: csv, every: 1000}
  - {type: vtk, every: 5000, bonds: false}   # polygons_*.vtp shows the shapes

stop:
  max_time: 0.5
