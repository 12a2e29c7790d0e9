# A misspelt key inside a materials entry: reported at the key with the nearest
# valid name; the key it was meant to be is then missing as well.
# expect: material_unknown_key.yaml:28:9: error: contacts[0].materials[0].nuu: unknown key 'nuu' for a 'materials' entry (did you mean 'nu'?); valid keys: group, E, nu, mu
# expect: material_unknown_key.yaml:26:9: error: contacts[0].materials[0]: missing required parameter 'nu' of a 'materials' entry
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
      - group: {y_above: 1}
        E: 2.0e11
        nuu: 0.25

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
