fracdem: 1
m: &m {type: triangular_lattice, nx: 6, ny: 4, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}
model: *m
