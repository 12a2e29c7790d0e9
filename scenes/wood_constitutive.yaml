# Spruce wood in the RT plane, constitutive test (docs/models/wood.md, Wittel et al. Fig. 12 and
# "Anisotropic Degradation of Wood"): one year ring of hexagonal cells, the walls
# Timoshenko beams, the vertical boundaries moved apart with failure suppressed.
# radial_angle 0 (here) loads along R and measures E_R; run it with
# --set model.radial_angle=90 to load along T and measure E_T (docs/models/wood.md,
# scripts/wood-moduli runs both). SI units; the ring is 1.049 mm wide (40 cells per
# file), the specimen one ring square: 35 files of 40 cells.
fracdem: 1
seed: 1

model:
  type: wood
  width: 1.04928e-3           # one ring width W = Σ l_R of a file's cells
  height: 1.04928e-3
  radial_angle: 0             # R along x: the load is along R
  tangential_size: 30.0e-6    # l_T of spruce tracheids
  cells_per_ring: 40
  cell_angle: 8               # θ of the radial walls in a cell with l_R = l_T (docs/models/wood.md)
  radial_size:                # l_R along the ring: small where Eq. 13 is dense (latewood)
    - {x: 0.0,  size: 20.0e-6}
    - {x: 0.03, size: 12.0e-6}
    - {x: 0.15, size: 15.0e-6}
    - {x: 0.3,  size: 28.0e-6}
    - {x: 0.5,  size: 35.0e-6}
    - {x: 1.0,  size: 38.0e-6}
  wall_density: 1500          # ρ_c; Eq. 13's constants are the defaults

bonds:                        # the cell-wall material across the fibres; widths per wall
  - {type: timoshenko_beam, family: radial, E: 10.0e9, b_over_a: 2.6}
  - {type: timoshenko_beam, family: tangential, E: 10.0e9, b_over_a: 2.6}

integrator:
  type: velocity_verlet
  dt: 6.0e-10                 # ω_max Δt ≈ 0.36 (the short, thick latewood walls are the fastest)

loading:                      # the vertical boundaries, along x only: free to contract
  - {type: velocity, group: {name: left}, v: [-1.0, 0], dofs: x}
  - {type: velocity, group: {name: right}, v: [1.0, 0], dofs: x}

damping: {type: viscous, gamma: 5.0e6}   # near 2 ω of the lowest specimen mode (≈ 3e6 rad/s)

quasi_static:
  strain_step: 1.0e-4
  max_strain: 1.0e-3
  kinetic_energy_ratio: 1.0e-8
  affine: true

output:
  - {type: csv, every: 1}

stop: {}
