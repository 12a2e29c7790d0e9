# Every materials entry needs its group: reported at the entry, with what a
# group looks like.
# expect: material_missing_group.yaml:26:9: error: contacts[0].materials[1]: missing required parameter 'group' of a 'materials' entry: particles of this material, chosen by name or reference position (expected a group such as {x_below: 0.5} (keys name, x_below, x_above, y_below, y_above, all))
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
    materials:
      - {group: {y_above: 1}, E: 2.0e11, nu: 0.25}
      - {E: 7.0e10, nu: 0.33}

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
