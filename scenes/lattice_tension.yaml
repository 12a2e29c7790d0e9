# A triangular lattice of central springs with Weibull strength, pulled apart
# at its left and right columns until it breaks in two.
# Units are consistent but arbitrary (spacing 1, spring stiffness 1, mass 1).
fracdem: 1
seed: 42

model:
  type: triangular_lattice
  nx: 200                 # particles per row
  ny: 100                 # rows
  spacing: 1.0
  fibre_fraction: 0.6     # radius from v_f (Wittel et al. Eq. 11): r = 0.4067
  density: 1.9245         # mass = density π r² = 1.0

bonds:
  - type: central_spring
    k: 1.0

fracture:
  - type: strain_rotation
    eps_max: {weibull: {scale: 0.02, shape: 4}}

integrator:
  type: velocity_verlet
  dt: 0.25                # ω_max Δt = √6 · 0.25 = 0.61, well below Verlet's limit of 2

loading:
  - type: velocity
    group: {x_below: 0.75}        # left edge: x = 0 (even rows) and x = 0.5 (odd rows)
    v: [-2.0e-3, 0]
    dofs: x                       # y free: the ends may contract
  - type: velocity
    group: {x_above: 198.75}      # right edge: x = 199 (even rows) and x = 199.5 (odd rows)
    v: [2.0e-3, 0]
    dofs: x

damping:
  type: viscous
  gamma: 0.005

output:
  - {type: csv, every: 100}
  - {type: vtk, every: 1000}

stop:
  broken_in_two: true
  max_steps: 100000
