# half_plane (built-in wall): six disks dropped onto a rising, damped floor with
# static friction (its tangential springs are history a checkpoint must carry),
# twenty steps. Tolerance 1e-10 relative, as in bond/central_spring.yaml.
plugin: half_plane
steps: 20
tolerance: 1.0e-10
perturb: {seed: 6, position: 0.05, velocity: 0.2, angular_velocity: 0.3}
scene: |
  fracdem: 1
  model: {type: random_disks, nx: 3, ny: 2, spacing: 1.0, r_min: 0.3, r_max: 0.45, density: 1.0}
  walls: [{type: half_plane, point: [0, 0.15], normal: [0, 1], E: 1000.0, nu: 0.3, gamma_n: 20, mu: 0.4, kt_ratio: 0.5, velocity: [0, 0.5]}]
  gravity: {g: [0, -9.81]}
  integrator: {type: velocity_verlet, dt: 1.0e-3}
  stop: {max_steps: 20}
# ---- reference: written by scripts/reference-generate, not by hand ----
reference:
  step0:
    "step": [0]
    "time": [0]
    "dt": [0.001]
    "E_pot": [0.009241591312914469]
    "E_kin": [0.051580020054284643]
    "fx": [0, 0, 0, 0, 0, 0]
    "fy": [-3.5704279679258808, 0.42651282269220658, -3.884853039817679, -2.8826640213689121, 
      -4.7067336606785792, -3.8369033976610094]
    "torque": [0, 0, 0, 0, 0, 0]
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
    "obs.kinetic_energy": [0.051580020054284643]
    "obs.potential_energy": [0.009241591312914469]
    "obs.wall0_fx": [0]
    "obs.wall0_fy": [-4.0145297762792946]
    "obs.wall0_ux": [0]
    "obs.wall0_uy": [0]
  after:
    "step": [20]
    "time": [0.020000000000000011]
    "dt": [0.001]
    "x": [0.49515197916968839, 1.4566908004694399, 2.4355075624363383, 0.53610937311516182, 
      1.4408187202892804, 2.5789134959604247]
    "y": [0.49994222405629901, 0.47998698701877002, 0.55495529237781871, 1.5244086120930891, 
      1.5369724968336167, 1.5315023772249026]
    "vx": [-0.17746081152879856, -0.14557245311673486, -0.03625346202144044, 0.19842145334250635, 
      0.043417990860711436, 0.18004472617368814]
    "vy": [-0.34548329206550954, 0.20924109822416098, -0.38263299260208261, -0.13028751788097084, 
      -0.11052156194467738, -0.0092675566000229789]
    "theta": [0.0038842562702676186, 0.00024792203558356661, 0.000145804561700801, -0.0058609706078342639, 
      -0.0059054136905218818, -0.0045152657417736764]
    "omega": [0.19422472384538259, 0.040298542508039784, 0.0072902280850400507, -0.2930485303917133, 
      -0.29527068452609412, -0.22576328708868368]
    "breaks.element": []
    "breaks.cause": []
    "breaks.step": []
    "E_pot": [0.022456916337467429]
    "E_kin": [0.089823979705410908]
    "fx": [0.0014763813192909749, 0.27372739784366862, 0, 0, 0, 0]
    "fy": [2.6177083238139471, 1.1964386706095205, -3.884853039817679, -2.8826640213689121, 
      -4.7067336606785792, -3.8369033976610094]
    "torque": [0.00050219979573348143, 0.090493440883199827, 0, 0, 0, 0]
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
    "obs.kinetic_energy": [0.089823979705410908]
    "obs.potential_energy": [0.022456916337467429]
    "obs.wall0_fx": [-0.27520377916295957]
    "obs.wall0_fy": [-10.972591915936437]
    "obs.wall0_ux": [0]
    "obs.wall0_uy": [0.010000000000000005]
