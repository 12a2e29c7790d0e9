# Values inside a list entry are checked like any other, and named by their
# full path; an entry that is not a map is reported at the entry.
# expect: material_wrong_type.yaml:27:34: error: contacts[0].materials[1].E: expected a number > 0 (Pa), found 'steel'
# expect: material_wrong_type.yaml:28:9: error: contacts[0].materials[2]: expected a 'materials' entry: a map with the keys group, E, nu, mu, found '2.0e11'
# errors: 2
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
    materials:
      - {group: {y_above: 1}, E: 2.0e11, nu: 0.25}
      - {group: {x_below: 1}, E: steel, nu: 0.25}
      - 2.0e11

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
