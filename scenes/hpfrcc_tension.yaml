# High-performance fibre-reinforced cement composite under uniaxial tension
# (Wittel et al. "Fracture in HPFRCC", Figs. 19-20; docs/models/hpfrcc.md).
# A bar of 60 x 20 Voronoi polygons (the random lattice of Moukarzel and
# Herrmann, L_c = 1 mm, disorder a = 0.8) bonded by Timoshenko beams along the
# square lattice, with steel-hook fibres (L_f = 8 L_c) thrown at v_f = 0.2 and
# pulled out by the three-phase law of Wittel et al. Fig. 17. Broken neighbours touch by
# the overlap-area contact (Wittel et al. Eqs. 5-6). Wittel et al.'s parameter table: E_p =
# 10 MPa, E_b = 40 MPa, E_f = 210 MPa, gamma_N = 1e5, gamma_T = 0, nu = 0,
# rho = 5 g/cm^3, dt = 1e-6 s, eps_max = 0.03, theta_max = 3 deg, a = 0.8,
# L_c = 1, L_f = 8. The pull-out parameters (d1/L_c, F2/F1, d_f/L_c) and the fibre
# cross-section are not in the seed: docs/models/hpfrcc.md says how they were chosen.
# Units: SI, per unit thickness (plane model).
fracdem: 1
seed: 1

model:
  type: hpfrcc
  lattice: square
  nx: 60                      # 60 mm long
  ny: 20                      # 20 mm high
  spacing: 1.0e-3             # L_c
  disorder: 0.8               # a / L_c
  density: 5000               # rho = 5 g/cm^3
  fiber_volume_fraction: 0.2
  fiber_length: 8.0e-3        # L_f = 8 L_c
  fiber_width: 1.0e-4         # h_f: cross-section per unit thickness
  fiber_inclination: isotropic

bonds:
  - {type: timoshenko_beam, family: matrix, E: 4.0e7, b_over_a: 2}   # E_b; G = E/2 (nu = 0)
  - type: fiber_pullout
    family: fiber
    E: 2.1e8                  # E_f
    cell_size: 1.0e-3         # L_c, for the ratios below
    debond_strain: 0.02       # d1/L_c: debonding starts at F1 = E_f h_f d1/L_c
    force_ratio: 0.5          # F2/F1 after the hook is straightened
    hook_slip: 0.1            # d_f/L_c: slip over which the hook straightens

fracture:
  - {type: strain_rotation, family: matrix, eps_max: 0.03, theta_max: 0.0523599}   # 3 deg

contacts:
  - {type: polygon_overlap, E: 1.0e7, gamma_n: 1.0e5}   # E_p, gamma_N; gamma_T = 0: no friction

# Grips: the first and last 4 mm (L_f/2) of the bar move as rigid blocks. Fibres
# must lie inside the specimen, so within L_f/2 of an end fewer of them cross a
# section; with one-cell grips the bar broke there at v_f = 0.4 and 0.81
# (scripts/study_hpfrcc.py, first run). The grips hold that depleted zone.
loading:
  - {type: velocity, group: {x_below: 4.0e-3}, v: [-0.01, 0]}
  - {type: velocity, group: {x_above: 56.0e-3}, v: [0.01, 0]}

damping: {type: viscous, gamma: 2000}   # relaxes each load step (about 0.2 of the bar's lowest frequency)

integrator:
  type: velocity_verlet
  dt: 1.0e-6                  # Wittel et al.'s dt

quasi_static:                 # to 8 %: a crack opening of 4 mm pulls the crossing fibres out
  strain_step: 5.0e-4         # 25 load steps to the peak near 1.3 %
  max_strain: 0.08
  kinetic_energy_ratio: 1.0e-6
  max_relax_steps: 20000
  affine: true

analyses:
  - {type: hpfrcc, axis: x, join_distance: 1.5e-3}

output:
  - {type: csv, every: 1}
  - {type: vtk, every: 10, broken_bonds: true}   # the study scripts draw the cracks from the broken bonds

stop: {broken_in_two: true}
