# Eight mistakes in one scene: every one is reported, in the order the loader
# meets them (top-level keys first, then blocks), before anything is built.
# expect: many_errors.yaml:48:1: error: dampng: unknown top-level key 'dampng' (did you mean 'damping'?)
# expect: many_errors.yaml:12:10: error: fracdem: value out of range: expected a whole number in [1, 1], found 2
# expect: many_errors.yaml:17:7: error: model.nx: value out of range: expected a whole number in [2, 1e+08], found 1
# expect: many_errors.yaml:25:5: error: bonds[0].kk: unknown key 'kk' for bond plugin 'central_spring' (did you mean 'k'?)
# expect: many_errors.yaml:24:5: error: bonds[0]: expected exactly one of k, E for bond plugin 'central_spring', found none
# expect: many_errors.yaml:33:7: error: integrator.dt: expected a number > 0 (s), found 'fast'
# expect: many_errors.yaml:43:11: error: loading[1].dofs: expected one of xy, x, y, xyt, xt, yt, t, found 'z' (did you mean 'x'?)
# expect: many_errors.yaml:46:3: error: stop: expected max_steps or max_time (or both), found neither: a run needs an end
# errors: 8
fracdem: 2
seed: 42

model:
  type: triangular_lattice
  nx: 1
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
  dt: fast

loading:
  - type: velocity
    group: {x_below: 0.25}
    v: [-1.0e-3, 0]
    dofs: x
  - type: velocity
    group: {x_above: 5.25}
    v: [1.0e-3, 0]
    dofs: z

stop:
  broken_in_two: true

dampng: {type: viscous, gamma: 0.01}
