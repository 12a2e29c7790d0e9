# square_lattice generator: a 4 x 3 square lattice with diagonals.
# The replay records the particles (positions, masses, radii, groups,
# inertias, polygon vertices) and every bond table (ends, ids, rest lengths,
# widths, inclinations) as built. Tolerance 1e-12 relative: a generator does
# arithmetic without iteration, so only the last bits may differ elsewhere;
# indices and ids are integers and so compared exactly.
plugin: square_lattice
tolerance: 1.0e-12
scene: |
  fracdem: 1
  seed: 4
  model: {type: square_lattice, nx: 4, ny: 3, spacing: 1.0, density: 1.0, diagonals: true}
  bonds: [{type: central_spring, k: 1.0}]
  integrator: {type: velocity_verlet, dt: 1.0e-3}
  stop: {max_steps: 1}
# ---- reference: written by scripts/reference-generate, not by hand ----
reference:
  built:
    "x": [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3]
    "y": [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2]
    "mass": [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
    "radius": [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
    "group": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    "bonds0..i": [0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 7, 7, 8, 9, 10]
    "bonds0..j": [1, 4, 5, 4, 2, 5, 6, 5, 3, 6, 7, 6, 7, 5, 8, 9, 8, 6, 9, 10, 9, 7, 10, 11, 10, 11, 9, 10, 11]
    "bonds0..id": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 
      25, 26, 27, 28]
    "bonds0..rest_length": [1, 1, 1.4142135623730951, 1.4142135623730951, 1, 1, 1.4142135623730951, 
      1.4142135623730951, 1, 1, 1.4142135623730951, 1.4142135623730951, 1, 1, 1, 1.4142135623730951, 
      1.4142135623730951, 1, 1, 1.4142135623730951, 1.4142135623730951, 1, 1, 1.4142135623730951, 
      1.4142135623730951, 1, 1, 1, 1]
    "section_x": [3]
    "section_y": [4]
