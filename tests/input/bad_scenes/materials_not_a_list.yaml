# hertz_disk's materials is a list of sub-blocks: a single map where the list
# belongs is reported at the map, with the keys an entry takes.
# expect: materials_not_a_list.yaml:24:16: error: contacts[0].materials: expected a list of maps, each with the keys group, E, nu, mu, found a map
# errors: 1
fracdem: 1
seed: 42

model:
  type: triangular_lattice
  nx: 6
  ny: 4
  spacing: 1.0
  fibre_fraction: 0.6
  density: 1.9245

bonds:
  - type: central_spring
    k: 1.0

contacts:
  - type: hertz_disk
    E: 1.0e9
    nu: 0.3
    materials: {group: {y_above: 1}, E: 2.0e11, nu: 0.25}

fracture:
  - type: strain_rotation
    eps_max: {weibull: {scale: 0.02, shape: 4}}

integrator:
  type: velocity_verlet
  dt: 0.1

loading:
  - type: velocity
    group: {x_below: 0.25}
    v: [-1.0e-3, 0]
    dofs: x
  - type: velocity
    group: {x_above: 5.25}
    v: [1.0e-3, 0]
    dofs: x

stop:
  max_steps: 100
