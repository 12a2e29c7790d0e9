# random_disks with container walls and a tiny (valid: > 0) wall_spacing: the number of
# container disks, length / (wall_spacing 2 r_max), is far beyond std::size_t and the
# cast is undefined (UBSan float-cast-overflow in the steps lambda of
# models/random_disks/random_disks.cpp); a release build goes on with a garbage count.
fracdem: 1
model: {type: random_disks, nx: 2, ny: 2, spacing: 0.01, r_min: 0.004, r_max: 0.005, density: 2500, walls: true, wall_spacing: 1e-300}
contacts: [{type: hertz_disk, E: 1.0e10, nu: 0.3}]
integrator: {type: velocity_verlet, dt: 1.0e-6}
stop: {max_steps: 10}
