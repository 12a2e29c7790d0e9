# A scene without model and stop: each missing block is its own error, at the
# top of the file.
# expect: missing_blocks.yaml:1:1: error: model: missing 'model': expected a generator block such as {type: triangular_lattice, ...}
# expect: missing_blocks.yaml:1:1: error: stop: missing 'stop': expected a map with max_steps or max_time (and optionally broken_in_two)
# errors: 2
fracdem: 1
seed: 42


bonds:
  - type: central_spring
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

