# csv output: observables.csv and breaks.csv of a 5 x 3 beam lattice pulled
# apart until beams break, written every 5 steps over 60. The replay records
# every number of every file (a text cell, such as a family name, as a
# checksum). Tolerance 1e-10 relative, as in bond/central_spring.yaml.
plugin: csv
tolerance: 1.0e-10
scene: |
  fracdem: 1
  seed: 3
  model: {type: square_lattice, nx: 5, ny: 3, spacing: 1.0, density: 1.0}
  bonds: [{type: timoshenko_beam, E: 100.0, width: 0.3}]
  fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}, theta_max: 0.1}]
  loading:
    - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}
    - {type: velocity, group: {x_above: 3.5}, v: [2.0, 0.5]}
  integrator: {type: velocity_verlet, dt: 0.005}
  output: [{type: csv, every: 5}]
  stop: {max_steps: 60}
# ---- reference: written by scripts/reference-generate, not by hand ----
reference:
  files:
    "breaks.csv:step": [2, 2, 3]
    "breaks.csv:time": [0.01, 0.01, 0.014999999999999999]
    "breaks.csv:element": [15, 21, 6]
    "breaks.csv:bond_law": [516687818, 516687818, 516687818]
    "breaks.csv:family": [671913016, 671913016, 671913016]
    "breaks.csv:bond": [15, 21, 6]
    "breaks.csv:x": [3.5100037509800002, 3.5100037509800002, 3.51501500017]
    "breaks.csv:y": [1.0025000793800001, 2.0025000793799999, 0.0037503329698000002]
    "breaks.csv:cause": [3349910128, 3349910128, 3349910128]
    "observables.csv:time": [0, 0.025000000000000001, 0.050000000000000003, 0.074999999999999997, 
      0.10000000000000001, 0.125, 0.14999999999999999, 0.17499999999999999, 0.20000000000000001, 
      0.22500000000000001, 0.25, 0.27500000000000002, 0.29999999999999999]
    "observables.csv:step": [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60]
    "observables.csv:dt": [0.0050000000000000001, 0.0050000000000000001, 0.0050000000000000001, 
      0.0050000000000000001, 0.0050000000000000001, 0.0050000000000000001, 0.0050000000000000001, 
      0.0050000000000000001, 0.0050000000000000001, 0.0050000000000000001, 0.0050000000000000001, 
      0.0050000000000000001, 0.0050000000000000001]
    "observables.csv:strain": [0, 0.012500000000000001, 0.025000000000000001, 0.037499999999999999, 
      0.050000000000000003, 0.0625, 0.074999999999999997, 0.087499999999999994, 0.10000000000000001, 0.1125, 
      0.125, 0.13750000000000001, 0.14999999999999999]
    "observables.csv:stress": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "observables.csv:load": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "observables.csv:broken_bonds": [0, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3]
    "observables.csv:intact_bonds": [22, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19]
    "observables.csv:kinetic_energy": [6.375, 6.37506044629, 6.3750580565300003, 6.3750538007899999, 
      6.3750482904299997, 6.3750422869000003, 6.3750365671400004, 6.3750317920499997, 6.37502840361, 
      6.3750265692100001, 6.37502618116, 6.3750269075699997, 6.3750282799400004]
    "observables.csv:potential_energy": [0, 3.8495355503699998e-07, 2.7756051142399999e-06, 
      7.0329001020600002e-06, 1.25451911021e-05, 1.8550688918300001e-05, 2.4272127196e-05, 
      2.9048334020100001e-05, 3.2437188369600003e-05, 3.4271314466499997e-05, 3.4658517271499999e-05, 
      3.3930914441800001e-05, 3.2557260203800001e-05]
