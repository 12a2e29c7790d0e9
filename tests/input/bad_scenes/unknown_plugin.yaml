# A misspelt plugin name: reported at the type value, with the nearest
# available name and the file that was looked for, and where (@PLUGIN_DIRS@ stands
# for the catalog's default folders).
# expect: unknown_plugin.yaml:19:11: error: bonds[0].type: unknown bond plugin 'centrl_spring' (did you mean 'central_spring'?)
# expect: ; searched for libfracdem_bond_centrl_spring.so in: @PLUGIN_DIRS@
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
  - type: centrl_spring
    k: 1.0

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
