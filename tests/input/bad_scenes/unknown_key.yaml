# A misspelt parameter of a bond law: reported at the key, with the nearest
# valid name; k is then missing, so the k-or-E rule fails as well.
# expect: unknown_key.yaml:20:5: error: bonds[0].kk: unknown key 'kk' for bond plugin 'central_spring'
# expect: (did you mean 'k'?); valid keys: k, E, width, family, type
# expect: unknown_key.yaml:19:5: error: bonds[0]: expected exactly one of k, E for bond plugin 'central_spring', found none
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
    kk: 1.0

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
