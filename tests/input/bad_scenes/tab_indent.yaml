# A tab where YAML wants spaces: the parser's own message says nothing of it.
# expect: tab_indent.yaml:8:6: error: malformed YAML: illegal map value; line 8 is indented with a tab: YAML indents with spaces only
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
