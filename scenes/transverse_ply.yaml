# Transverse ply cracking (docs/models/transverse_ply.md, Wittel et al. Figs. 6-10) at the
# paper's size: n_x = 800 fibre columns, n_y = 10 fibres thick, m = 4, a_i = 3 (Wittel et al.
# Fig. 9c-f).
# Units are consistent but arbitrary: spacing 1, spring stiffness 1, fibre mass 1.
fracdem: 1
seed: 1

model:
  type: transverse_ply
  nx: 800                  # fibre columns (ply length 800 × 0.866)
  ny: 10                   # fibres across the thickness
  spacing: 1.0
  fibre_fraction: 0.6      # r_f = 0.4067 (Wittel et al. Eq. 11)
  density: 1.9245          # fibre mass density π r_f² ρ = 1

bonds:
  - {type: central_spring, family: bulk, k: 1.0}
  - {type: central_spring, family: interface, k: 1.0}

fracture:                  # Weibull thresholds of shape m; the interface a_i times stronger
  - {type: strain_rotation, family: bulk, eps_max: {weibull: {scale: 0.01, shape: 4}}}
  - {type: strain_rotation, family: interface, eps_max: {weibull: {scale: 0.01, shape: 4}}, strength_factor: 3}

contacts:                  # fibres whose bond broke touch by Hertz
  - {type: hertz_disk, E: 1.0, nu: 0.3}

integrator:
  type: velocity_verlet
  dt: 0.2                  # ω_max Δt ≈ 0.5 (the runner prints ω_max); Verlet's limit is 2

loading:                   # the sub-laminates: both rails stretched together
  - {type: stretch, group: {name: rails}, axis: x, strain_rate: 1.0}

damping:                   # relaxes each load step: near critical for the slowest modes of
  type: viscous            # a 10-fibre-thick ply held by its rails (ω ≈ 0.3)
  gamma: 0.3

quasi_static:              # docs/scene-format.md "quasi_static"
  strain_step: 5.0e-5      # 1/30 of the first-break strain: the first steps are elastic (E0)
  max_strain: 0.03
  kinetic_energy_ratio: 1.0e-8   # relaxed: E_kin <= 1e-8 E_pot and 100 steps without a break
  quiet_steps: 100
  affine: true             # every fibre follows the increment, the ends and cracks relax
  until:
    - {observable: delaminated_fraction, at_least: 0.95}    # fully delaminated
    - {observable: segmentation_cracks, unchanged_for: 100}  # saturated

analyses:
  - {type: transverse_ply}

output:
  - {type: csv, every: 1}
  - {type: vtk, every: 50, broken_bonds: true}   # the study scripts draw the cracks from the broken bonds

stop: {}
