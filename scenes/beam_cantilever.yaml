# Cantilever of 20 Timoshenko beam elements under a tip load, relaxed to static
# equilibrium by damped dynamics (docs/physics.md, "Timoshenko beam").
#
# Length L = 1, width h = 0.1 (L/h = 10), E = 1000, G = E/2 (the beam law's default
# b/a = 2), unit thickness: A = h = 0.1, I = h³/12 = 8.333e-5, EI = 0.08333, GA = 50.
# Tip load P = 2.5e-4 downwards. Small-deflection Timoshenko theory:
#   tip deflection  P L³/(3 E I) + P L/(G A) = 1.000e-3 + 5.0e-6 = 1.005e-3 (shear part 0.5 %)
#   tip rotation    P L²/(2 E I)             = 1.5e-3 (clockwise, i.e. −1.5e-3)
# The deflection is 1e-3 L, so geometric nonlinearity is of order (δ/L)² = 1e-6.
# Read the result from the last particles_*.vtp: `displacement` (y) and `rotation` of
# the tip node (id 20). The run stops at static equilibrium after 47 545 steps with
# tip deflection −1.004945e-3 and rotation −1.499924e-3, 0.006 % and 0.005 % from the
# analytic values; the tip moves in x by −6.0e-7 (the arc shortening ≈ 0.6 δ²/L).
fracdem: 1
seed: 1

model:
  type: square_lattice
  nx: 21                  # 21 nodes, 20 elements of length s = 0.05
  ny: 1
  spacing: 0.05
  density: 1.0            # node mass density s² = 0.0025, inertia m s²/6 = 1.04e-6

bonds:
  - type: timoshenko_beam
    E: 1000.0
    width: 0.1

integrator:
  type: velocity_verlet
  # The stiffest mode is a node rotating against its beams: ω ≈ 2 √(8 E I/(s I_node)) = 7155,
  # so ω Δt = 0.5, a quarter of Verlet's limit (tests/physics/test_timoshenko_beam.cpp).
  dt: 7.0e-5

loading:
  - type: velocity                # clamp: x, y and the rotation of the node at x = 0 held
    group: {x_below: 0.025}
    v: [0, 0]
    dofs: xyt
  - type: force                   # tip load, applied at once
    group: {x_above: 0.975}
    F: [0, -2.5e-4]

damping:
  type: viscous
  # Critical for the first bending mode: ω1 = 3.516 √(E I/(μ L⁴)) = 4.54 with μ = m/s = 0.05.
  gamma: 9.0

output:
  - {type: csv, every: 1000}
  - {type: vtk, every: 20000}

stop:
  residual_force: 2.5e-9          # 1e-5 P: the largest out-of-balance force or moment left
  max_steps: 2000000
