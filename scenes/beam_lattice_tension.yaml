# Tension test of a square lattice of Timoshenko beams whose elements break by
# stretching and by bending (Wittel et al. Eq. 10 with both terms, docs/physics.md).
# Units are consistent but arbitrary: spacing 1, E 1, node mass 1.
# In ParaView colour the bonds by `break_cause` (0 intact, 1 strain, 2 rotation,
# 3 both) and threshold on `broken` to see the cracks (docs/paraview.md).
fracdem: 1
seed: 42

model:
  type: square_lattice
  nx: 100                 # 100 × 50 = 5000 nodes, 9850 beams (4950 along x, 4900 along y)
  ny: 50
  spacing: 1.0
  density: 1.0            # node mass 1, moment of inertia 1/6

bonds:
  - type: timoshenko_beam
    E: 1.0
    width: 0.2            # A = 0.2, I = 6.67e-4; axial stiffness E A / l0 = 0.2

fracture:
  - type: strain_rotation
    # p = (ε⁺/ε_max)² + max(|φ_i|, |φ_j|)/θ_max ≥ 1 breaks a beam; both thresholds per beam.
    eps_max: {weibull: {scale: 0.01, shape: 4}}     # mean 0.0091
    theta_max: {weibull: {scale: 0.04, shape: 4}}   # mean 0.036 rad (2.1°)

integrator:
  type: velocity_verlet
  # Stiffest mode: the axial chain, ω_max ≈ 2 √(0.2/1) = 0.89; ω_max Δt = 0.45.
  dt: 0.5

loading:
  - type: velocity                # left column, pulled along x, free in y and θ
    group: {x_below: 0.5}
    v: [-2.0e-4, 0]
    dofs: x
  - type: velocity                # right column
    group: {x_above: 98.5}
    v: [2.0e-4, 0]
    dofs: x

damping:
  type: viscous
  gamma: 0.01             # light: below 2 ω1 of the lowest longitudinal mode (ω1 ≈ 0.014)

output:
  - {type: csv, every: 100}
  - {type: vtk, every: 500}

stop:
  broken_in_two: true
  max_steps: 100000
