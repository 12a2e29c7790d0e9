# fiber_pullout (Wittel et al. Fig. 17, docs/physics.md "Fibre pull-out"): two fibres,
# one inclined, in an 8 x 4 block of beams; the right half is pulled away so the
# fibres debond and slip (phases A and B) within the twenty steps, with the slip
# history committed after each step. Tolerance 1e-10 relative, as in
# bond/central_spring.yaml.
plugin: fiber_pullout
steps: 20
tolerance: 1.0e-10
perturb: {seed: 3, position: 0.01, rotation: 0.01}
scene: |
  fracdem: 1
  seed: 1
  model:
    type: hpfrcc
    nx: 8
    ny: 4
    spacing: 1.0
    disorder: 0
    density: 1.0
    fiber_width: 0.1
    fibers:
      - {from: [2.5, 1.5], to: [5.5, 1.5], inclination: 0}
      - {from: [1.5, 2.5], to: [6.5, 2.5], inclination: 40}
  bonds:
    - {type: timoshenko_beam, family: matrix, E: 40.0, b_over_a: 2}
    - {type: fiber_pullout, family: fiber, E: 200.0, cell_size: 1.0, debond_strain: 0.02, force_ratio: 0.5, hook_slip: 0.1}
  fracture:
    - {type: strain_rotation, family: matrix, eps_max: 0.03, theta_max: 0.05}
  loading:
    - {type: velocity, group: {x_below: 4.0}, v: [0, 0], dofs: xyt}
    - {type: velocity, group: {x_above: 4.0}, v: [0.5, 0], dofs: xyt}
  integrator: {type: velocity_verlet, dt: 0.01}
  stop: {max_steps: 20}
# ---- reference: written by scripts/reference-generate, not by hand ----
reference:
  step0:
    "step": [0]
    "time": [0]
    "dt": [0.01]
    "E_pot": [0]
    "E_kin": [2]
    "fx": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "fy": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "torque": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0.timoshenko_beam.strain": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0.timoshenko_beam.axial_force": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0.timoshenko_beam.shear_force": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0.timoshenko_beam.ti": [-0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0]
    "bonds0.timoshenko_beam.tj": [-0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0]
    "bonds0.timoshenko_beam.broken": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds1.fiber_pullout.strain": [0, 0]
    "bonds1.fiber_pullout.axial_force": [0, 0]
    "bonds1.fiber_pullout.shear_force": [0, 0]
    "bonds1.fiber_pullout.ti": [0, 0]
    "bonds1.fiber_pullout.tj": [0, 0]
    "bonds1.fiber_pullout.broken": [0, 0]
    "contacts.i": []
    "contacts.j": []
    "contacts.overlap": []
    "contacts.normal_force": []
    "obs.time": [0]
    "obs.step": [0]
    "obs.dt": [0.01]
    "obs.strain": [0]
    "obs.stress": [0]
    "obs.load": [0]
    "obs.broken_bonds": [0]
    "obs.intact_bonds": [54]
    "obs.kinetic_energy": [2]
    "obs.potential_energy": [0]
  after:
    "step": [20]
    "time": [0.20000000000000004]
    "dt": [0.01]
    "x": [0.5, 1.5, 2.5, 3.5, 4.5999999999999996, 5.5999999999999996, 6.5999999999999996, 7.5999999999999996, 
      0.5, 1.5, 2.5, 3.5, 4.5999999999999996, 5.5999999999999996, 6.5999999999999996, 7.5999999999999996, 
      0.5, 1.5, 2.5, 3.5, 4.5999999999999996, 5.5999999999999996, 6.5999999999999996, 7.5999999999999996, 
      0.5, 1.5, 2.5, 3.5, 4.5999999999999996, 5.5999999999999996, 6.5999999999999996, 7.5999999999999996]
    "y": [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 2.5, 2.5, 2.5, 2.5, 
      2.5, 2.5, 2.5, 2.5, 3.5, 3.5, 3.5, 3.5, 3.5, 3.5, 3.5, 3.5]
    "vx": [0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0, 
      0, 0, 0, 0.5, 0.5, 0.5, 0.5]
    "vy": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "theta": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "omega": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "breaks.element": [6, 21, 36, 48]
    "breaks.cause": [1, 1, 1, 1]
    "breaks.step": [6, 6, 6, 6]
    "E_pot": [0.02133648177666924]
    "E_kin": [2]
    "fx": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.32000000000000073, 0, 0, -0.32000000000000073, 0, 0, 0, 
      0.23472963553338522, 0, 0, 0, 0, -0.23472963553338522, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "fy": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "torque": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0.timoshenko_beam.strain": [0, 0, 0, 0, 0, 0, 0.099999999999999645, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 
      0, 0, 0, 0, 0.099999999999999645, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.099999999999999645, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0.099999999999999645, 0, 0, 0]
    "bonds0.timoshenko_beam.axial_force": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0.timoshenko_beam.shear_force": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0.timoshenko_beam.ti": [-0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0]
    "bonds0.timoshenko_beam.tj": [-0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, 
      -0, -0, -0, -0, -0, -0, -0]
    "bonds0.timoshenko_beam.broken": [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
    "bonds1.fiber_pullout.strain": [0.033333333333333215, 0.019999999999999928]
    "bonds1.fiber_pullout.axial_force": [0.32000000000000073, 0.23472963553338522]
    "bonds1.fiber_pullout.shear_force": [0, 0]
    "bonds1.fiber_pullout.ti": [0, 0]
    "bonds1.fiber_pullout.tj": [0, 0]
    "bonds1.fiber_pullout.broken": [0, 0]
    "contacts.i": []
    "contacts.j": []
    "contacts.overlap": []
    "contacts.normal_force": []
    "obs.time": [0.20000000000000004]
    "obs.step": [20]
    "obs.dt": [0.01]
    "obs.strain": [0.024999999999999911]
    "obs.stress": [0.13868240888334649]
    "obs.load": [0.55472963553338595]
    "obs.broken_bonds": [4]
    "obs.intact_bonds": [50]
    "obs.kinetic_energy": [2]
    "obs.potential_energy": [0.02133648177666924]
