# Spruce wood in the RT plane, fracture of a notched specimen (docs/models/wood.md, Wittel et al.
# "Anisotropic Degradation of Wood", Figs. 13-14). TR: load along T, the crack runs along R between the radial files: peeling, smooth
# crack surfaces (Wittel et al. Fig. 14).
# One year ring square (1.05 mm), a slot from the top edge to just below mid-height. Pins a
# quarter of the width beyond each vertical boundary, joined to it by rigid links, are
# moved apart; the ends turn about them as the crack opens (links hinged at the nodes). Cell and wall values as in
# scenes/wood_constitutive.yaml; docs/models/wood.md.
# In ParaView colour the bonds by break_cause (5 peeling, 6 wall tension, 7 wall bending).
fracdem: 1
seed: 1

model:
  type: wood
  width: 1.04928e-3
  height: 1.04928e-3
  radial_angle: 90
  tangential_size: 30.0e-6
  cells_per_ring: 40
  cell_angle: 8
  radial_size:
    - {x: 0.0,  size: 20.0e-6}
    - {x: 0.03, size: 12.0e-6}
    - {x: 0.15, size: 15.0e-6}
    - {x: 0.3,  size: 28.0e-6}
    - {x: 0.5,  size: 35.0e-6}
    - {x: 1.0,  size: 38.0e-6}
  notch_depth: 0.5e-3           # to just below mid-height
  notch_width: 60.0e-6

bonds:
  - {type: timoshenko_beam, family: radial, E: 10.0e9, b_over_a: 2.6}
  - {type: timoshenko_beam, family: tangential, E: 10.0e9, b_over_a: 2.6}

fracture:                     # p1 peeling (per node), p2 cell wall (per wall), Weibull disorder
  - type: wood_peeling_wall
    p1: {weibull: {scale: 30.0e6, shape: 8}}
    p2: {weibull: {scale: 100.0e6, shape: 8}}

integrator:
  type: velocity_verlet
  dt: 6.0e-10

loading:                      # pins on the specimen's axis, 0.26 mm beyond its edges
  - {type: pin, group: {name: left}, pin: [-0.262e-3, 0.52464e-3], v: [-1.0, 0], damping: 5.0e6, joints: hinged}
  - {type: pin, group: {name: right}, pin: [1.3117e-3, 0.52464e-3], v: [1.0, 0], damping: 5.0e6, joints: hinged}

damping: {type: viscous, gamma: 5.0e6}

quasi_static:
  strain_step: 1.0e-4
  max_strain: 0.006
  kinetic_energy_ratio: 1.0e-6
  max_relax_steps: 40000
  affine: true

analyses:
  - {type: wood}

output:
  - {type: csv, every: 1}
  - {type: vtk, every: 10, broken_bonds: true}   # the study scripts draw the cracks from the broken bonds

stop: {broken_in_two: true}
