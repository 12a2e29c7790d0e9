# One fibre pulled out of a block: the single-fibre curve of Wittel et al. Fig. 17
# (docs/physics.md "Fibre pull-out"; docs/models/hpfrcc.md). A block of 24 x 8 square cells
# (L_c = 1 mm, no disorder) carries one fibre, 8 mm long, bonded at the centres
# of the cells nearest its ends (x = 8.5 and 16.5 mm at mid-height). The left
# half is held and the right half moved rigidly to the right: the matrix bonds
# across x = 12 mm break at once (the crack), and the fibre is pulled out through
# debonding (A), hook straightening (B) and friction (C). `load` in
# observables.csv is the fibre's force; the opening is strain x 12 mm (the gauge
# between the two halves' mean positions). Try --set model.fibers[0].inclination=30
# for an inclined fibre: the curve scales by cos(theta) in force and opening.
fracdem: 1
seed: 1

model:
  type: hpfrcc
  nx: 24
  ny: 8
  spacing: 1.0e-3
  disorder: 0
  density: 5000
  fiber_width: 1.0e-4
  fibers: [{from: [8.5e-3, 4.5e-3], to: [16.5e-3, 4.5e-3], inclination: 0}]

bonds:
  - {type: timoshenko_beam, family: matrix, E: 4.0e7, b_over_a: 2}
  - {type: fiber_pullout, family: fiber, E: 2.1e8, cell_size: 1.0e-3, debond_strain: 0.02, force_ratio: 0.5, hook_slip: 0.1}

fracture:
  - {type: strain_rotation, family: matrix, eps_max: 0.03, theta_max: 0.0523599}

loading:                      # every particle is prescribed: the halves move as rigid blocks
  - {type: velocity, group: {x_below: 12.0e-3}, v: [0, 0], dofs: xyt}
  - {type: velocity, group: {x_above: 12.0e-3}, v: [0.1, 0], dofs: xyt}

integrator:
  type: velocity_verlet
  dt: 1.0e-6

analyses:
  - {type: hpfrcc, axis: x, join_distance: 1.5e-3}

output:
  - {type: csv, every: 100}
  - {type: vtk, every: 5000}

stop: {max_time: 0.05}        # 5 mm: past the full pull-out of the 4 mm embedded half (theta = 0; an inclined
                              # fibre needs an opening of L_e / cos(theta) = 4 mm / cos^2(theta): raise max_time)
