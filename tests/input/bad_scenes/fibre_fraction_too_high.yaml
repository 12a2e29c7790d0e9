# Disks of a triangular lattice cannot fill more than π/(2√3) = 0.9069 of the
# plane (Wittel et al. Eq. 11): the upper bound is inclusive, the lower exclusive.
# expect: fibre_fraction_too_high.yaml:13:19: error: model.fibre_fraction: value out of range: expected a number in (0, 0.9069], found 0.95
# errors: 1
fracdem: 1
seed: 42

model:
  type: triangular_lattice
  nx: 6
  ny: 4
  spacing: 1.0
  fibre_fraction: 0.95
  density: 1.9245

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

stop:
  max_steps: 100
