# Plane Poiseuille flow from rest (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214-226, section 4.1): fluid
# between two fixed plates L = 1e-3 m apart (walls at y = 0 and y = L), periodic along x, driven from rest at t = 0
# by a body force F = 2e-4 m/s^2 along x; nu = 1e-6 m^2/s, rho = 1000 kg/m^3, no gravity. Steady centreline speed
# F L^2 / (8 nu) = 2.5e-5 m/s (Reynolds number 2.5e-2), reached after a few L^2 / (pi^2 nu) = 0.1 s.
# Reference (series solution, Morris et al. eq. 21):
#   v(y,t) = F/(2 nu) y (L - y) - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2)
# Validation: tools/validate (docs/validation.md), profiles at t = 0.0225, 0.045, 0.1125 s and at t = 1 s, where the
# transient is 5e-5 of the steady profile.
#
# Resolution: dx = L/40 (the default resolution of the validation; tools/validate also runs L/10, L/20 and L/80
# with the same layout scaled to the spacing).
# Geometry: the plates are wall_box blocks 3 layers thick (the support 2h = 2.6 dx), whose first layer sits dx/2
# outside the wall face like a tank's. The period along x is 10 dx = 2.5e-4 m: the flow does not depend on x, and
# the fluid and wall boxes span the period exactly so that the lattice is periodic.
#
# Numerical choices (measured; docs/validation.md):
# * kernel: the cubic spline with h = 1.3 dx. On a regular lattice the viscous operator (book eq. 1-7) returns
#   c nu lap(u) with a lattice factor c that does not tend to 1 when dx is refined at fixed h/dx: c = 0.963 for the
#   default Wendland C2 (the steady profile comes out 1/c - 1 = 3.9% too fast at every resolution), 0.9998 for the
#   cubic spline (tests/test_operators.cpp prints c; docs/validation.md has the Wendland C2 run for comparison).
# * pressure_solver.atol: the pressure of this flow is zero up to the discretisation (|p| < 1e-6 Pa). With the
#   default atol = 1e-50, CG + BoomerAMG on this pure-Neumann PPE (no free surface) stops with
#   DIVERGED_INDEFINITE_PC once the preconditioned residual has fallen about 1e-5 below |p| (reported as a solver
#   problem). atol = 1e-10 (preconditioned residual norm, of the order of the pressure error in Pa) stops the
#   solve before that; at L/40 the velocities then agree with a GMRES + BoomerAMG solve at the default tolerances
#   to 2e-10 of the centreline speed.
name: poiseuille
dimension: 2
scheme: isph
particle_spacing: 2.5e-5
kernel:
  type: cubic_spline
  h_over_dx: 1.3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
gravity: [0.0, 0.0]
body_force: [2.0e-4, 0.0]
periodic: [true, false]
domain:
  min: [0.0, -0.5e-3]
  max: [2.5e-4, 1.5e-3]
time:
  end: 1.0
  output_interval: 0.0225
pressure_solver:
  atol: 1.0e-10
geometry:
  - type: wall_box
    group: lower_plate
    min: [0.0, -7.5e-5]
    max: [2.5e-4, 0.0]
  - type: wall_box
    group: upper_plate
    min: [0.0, 1.0e-3]
    max: [2.5e-4, 1.075e-3]
  - type: fluid_box
    min: [0.0, 0.0]
    max: [2.5e-4, 1.0e-3]
