# A bonded disk lattice (central springs with Weibull strength) flies into a rigid
# wall and fragments: bonds, fracture, Hertz contact between the pieces and a wall
# in one scene. The broken bonds' particles become contact pairs as they break.
fracdem: 1
seed: 11

model:
  type: triangular_lattice
  nx: 60                  # particles per row
  ny: 30                  # rows
  spacing: 1.0
  radius: 0.5             # touching disks
  density: 1.2732         # mass = density π r² = 1.0

bonds:
  - type: central_spring
    k: 1000.0

fracture:
  - type: strain_rotation
    eps_max: {weibull: {scale: 0.01, shape: 4}}

contacts:
  - type: hertz_disk      # between particles whose bond broke
    E: 2000.0
    nu: 0.3
    gamma_n: 2.0
    mu: 0.3
    gamma_t: 20.0

walls:
  - type: half_plane      # the target, 2 units to the right of the lattice
    point: [61.5, 0]
    normal: [-1, 0]
    E: 2000.0
    nu: 0.3
    gamma_n: 2.0

loading:
  - type: initial_velocity
    group: {all: true}
    v: [1.0, 0]           # impact speed 1: the spring wave speed is about 30

integrator:
  type: velocity_verlet
  dt: 0.005               # ω_max Δt = √6 √(k/m) Δt = 0.39; Hertz stiffer at large overlap: keep it small

output:
  - {type: csv, every: 50}
  - {type: vtk, every: 500}

stop:
  max_time: 40
