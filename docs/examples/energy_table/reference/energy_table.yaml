# energy_table (docs/examples/energy_table): energies.csv of a 5 x 3 beam
# lattice pulled apart until beams break, written every 5 steps over 60. The
# replay records every number of the file. Tolerance 1e-10 relative, as the
# kernel's tests/reference/output/csv.yaml.
plugin: energy_table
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
  output: [{type: energy_table, every: 5}]
  stop: {max_steps: 60}
# ---- reference: written by scripts/reference-generate, not by hand ----
reference:
  files:
    "energies.csv:step": [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60]
    "energies.csv:time": [0, 0.025000000000000001, 0.049999999999999996, 0.074999999999999997, 
      0.10000000000000002, 0.12500000000000003, 0.15000000000000005, 0.17500000000000007, 
      0.20000000000000009, 0.22500000000000012, 0.25000000000000011, 0.27500000000000013, 0.30000000000000016]
    "energies.csv:kinetic": [6.375, 6.3750604462922151, 6.3750580565311044, 6.3750538007887272, 
      6.3750482904307439, 6.3750422869039554, 6.3750365671403717, 6.3750317920505619, 6.3750284036146274, 
      6.3750265692081127, 6.375026181156322, 6.3750269075653314, 6.3750282799437548]
    "energies.csv:potential": [0, 3.8495355503719173e-07, 2.775605114243463e-06, 7.032900102055317e-06, 
      1.2545191102115245e-05, 1.8550688918275915e-05, 2.427212719598781e-05, 2.9048334020146469e-05, 
      3.2437188369608229e-05, 3.4271314466451656e-05, 3.4658517271531882e-05, 3.3930914441837433e-05, 
      3.2557260203802319e-05]
    "energies.csv:total": [6.375, 6.3750608312457704, 6.375060832136219, 6.3750608336888295, 
      6.3750608356218459, 6.3750608375928737, 6.3750608392675678, 6.3750608403845819, 6.3750608408029974, 
      6.375060840522579, 6.3750608396735933, 6.3750608384797731, 6.375060837203959]
