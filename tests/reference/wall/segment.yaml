# segment (built-in wall): six disks between a floor segment and a tilted lid
# segment moving down onto them, twenty steps. Tolerance 1e-10 relative, as in
# bond/central_spring.yaml.
plugin: segment
steps: 20
tolerance: 1.0e-10
perturb: {seed: 7, position: 0.05, velocity: 0.2}
scene: |
  fracdem: 1
  model: {type: random_disks, nx: 3, ny: 2, spacing: 1.0, r_min: 0.3, r_max: 0.45, density: 1.0}
  walls:
    - {type: segment, a: [-1, 0.15], b: [3, 0.15], E: 1000.0, nu: 0.3, gamma_n: 20}
    - {type: segment, a: [-1, 1.5], b: [3, 1.3], E: 1000.0, nu: 0.3, mu: 0.3, velocity: [0, -1.0]}
  integrator: {type: velocity_verlet, dt: 1.0e-3}
  stop: {max_steps: 20}
# ---- reference: written by scripts/reference-generate, not by hand ----
reference:
  step0:
    "step": [0]
    "time": [0]
    "dt": [0.001]
    "E_pot": [14.961269742273148]
    "E_kin": [0.026751692939798784]
    "fx": [1.3588385303857286e-15, 0, 0, 2.4212744682896958, 3.3478742169255296, 4.2607297017958432]
    "fy": [3.8199849168938456, 0.35072789682792394, 0, 48.425489365795045, 66.957484338513694, 
      85.214594035921053]
    "contacts.i": []
    "contacts.j": []
    "contacts.overlap": []
    "contacts.normal_force": []
    "obs.time": [0]
    "obs.step": [0]
    "obs.dt": [0.001]
    "obs.strain": [0]
    "obs.stress": [0]
    "obs.load": [0]
    "obs.broken_bonds": [0]
    "obs.intact_bonds": [0]
    "obs.kinetic_energy": [0.026751692939798784]
    "obs.potential_energy": [14.961269742273148]
    "obs.wall0_fx": [-1.3588385303857286e-15]
    "obs.wall0_fy": [-4.1707128137217691]
    "obs.wall0_ux": [0]
    "obs.wall0_uy": [0]
    "obs.wall1_fx": [-10.029878387011069]
    "obs.wall1_fy": [-200.59756774022981]
    "obs.wall1_ux": [0]
    "obs.wall1_uy": [-0]
  after:
    "step": [20]
    "time": [0.020000000000000011]
    "dt": [0.001]
    "x": [0.46690859481334523, 1.4843076305802461, 2.5110650306647657, 0.50669279001608902, 
      1.4965081821539703, 2.6184589438231893]
    "y": [0.46457320304454047, 0.48835331435409263, 0.55941826975703612, 1.6042836321328497, 
      1.6158222036881618, 1.4975023617872441]
    "vx": [0.16030427224275337, -0.14629668047662056, 0.14560306491743955, 0.2059052600983122, 
      -0.050743713234147496, 0.13765451384754901]
    "vy": [0.19743692985527136, -0.017918014641403548, 0.019314966639984023, 2.5642491605118316, 
      2.3344932967055398, 3.6006582185433613]
    "breaks.element": []
    "breaks.cause": []
    "breaks.step": []
    "E_pot": [6.763457446512299]
    "E_kin": [4.8394397111304954]
    "fx": [-7.5024713244002452e-16, 0, 0, 1.4056775452299854, 2.1556856194867944, 2.6436445084293241]
    "fy": [2.1257678708863303, 0.26417686947485208, 0, 28.113550904600086, 43.113712389736556, 
      52.872890168588619]
    "contacts.i": []
    "contacts.j": []
    "contacts.overlap": []
    "contacts.normal_force": []
    "obs.time": [0.020000000000000011]
    "obs.step": [20]
    "obs.dt": [0.001]
    "obs.strain": [0]
    "obs.stress": [0]
    "obs.load": [0]
    "obs.broken_bonds": [0]
    "obs.intact_bonds": [0]
    "obs.kinetic_energy": [4.8394397111304954]
    "obs.potential_energy": [6.763457446512299]
    "obs.wall0_fx": [7.5024713244002452e-16]
    "obs.wall0_fy": [-2.3899447403611824]
    "obs.wall0_ux": [0]
    "obs.wall0_uy": [0]
    "obs.wall1_fx": [-6.2050076731461044]
    "obs.wall1_fy": [-124.10015346292525]
    "obs.wall1_ux": [0]
    "obs.wall1_uy": [-0.020000000000000011]
