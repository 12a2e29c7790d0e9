# Notched HPFRCC beam in three-point bending (Wittel et al. "Failure under bending",
# Figs. 21-22; docs/models/hpfrcc.md). A beam of 80 x 20
# Voronoi polygons (L_c = 1 mm, a = 0.8) with a 1 mm wide, 4 mm deep notch under
# mid-span, fibres at v_f = 0.2, rests on two rigid supports 70 mm apart; a rigid
# loading pin pushes mid-span down at 20 mm/s. The load-deflection curve of the
# pin is wall2_fy against wall2_uy in observables.csv (scripts/study_hpfrcc.py).
# Material as scenes/hpfrcc_tension.yaml (Wittel et al.'s parameter table).
# Dynamic run: the pin moves at a constant velocity with a light viscous damping
# (gamma = 200 1/s takes about 1 % of the peak load; docs/models/hpfrcc.md checks
# the rate by halving it). Units: SI, per unit thickness.
fracdem: 1
seed: 1

model:
  type: hpfrcc
  lattice: square
  nx: 80
  ny: 20
  spacing: 1.0e-3
  disorder: 0.8
  density: 5000
  notches: [{edge: bottom, at: 40.0e-3, depth: 4.0e-3, width: 1.0e-3}]
  fiber_volume_fraction: 0.2
  fiber_length: 8.0e-3
  fiber_width: 1.0e-4
  fiber_inclination: isotropic

bonds:
  - {type: timoshenko_beam, family: matrix, E: 4.0e7, b_over_a: 2}
  - {type: fiber_pullout, family: fiber, E: 2.1e8, cell_size: 1.0e-3, debond_strain: 0.02, force_ratio: 0.5, hook_slip: 0.1}

fracture:
  - {type: strain_rotation, family: matrix, eps_max: 0.03, theta_max: 0.0523599}

contacts:
  - {type: polygon_overlap, E: 1.0e7, gamma_n: 1.0e5}

# Two supports (4 mm bearing plates, friction holds the beam in place; 2 mm
# plates crushed the cells under them at v_f = 0.81) and the
# pin, each 10 um off the beam at the start: a rigid corner resting exactly on a
# cell edge is a zero-area contact whose linearisation the kernel's time-step
# check reads as a spurious stiff mode (omega dt = 7.4 at dt = 1e-6, against 0.37
# without it; the loaded contact runs stably). The deflection wall2_uy therefore
# includes the 20 um the pin travels before the beam is seated.
walls:
  - {type: segment, a: [5.0e-3, -5.01e-3], b: [5.0e-3, -0.01e-3], thickness: 4.0e-3, E: 1.0e7, nu: 0, gamma_n: 1.0e5, mu: 0.5, kt_ratio: 0.5}
  - {type: segment, a: [75.0e-3, -5.01e-3], b: [75.0e-3, -0.01e-3], thickness: 4.0e-3, E: 1.0e7, nu: 0, gamma_n: 1.0e5, mu: 0.5, kt_ratio: 0.5}
  - {type: segment, a: [40.0e-3, 25.01e-3], b: [40.0e-3, 20.01e-3], thickness: 4.0e-3, E: 1.0e7, nu: 0, gamma_n: 1.0e5, velocity: [0, -0.02]}

damping: {type: viscous, gamma: 200}

integrator:
  type: velocity_verlet
  dt: 1.0e-6

analyses:
  - {type: hpfrcc, axis: x, join_distance: 1.5e-3}

output:
  - {type: csv, every: 200}
  - {type: vtk, every: 5000, broken_bonds: true}   # the study scripts draw the cracks from the broken bonds

stop: {max_time: 0.3}         # 6 mm of pin travel: past the peak (1.1 mm at v_f = 0.001, 2.7 mm at 0.81) into the fibre-bridged tail
