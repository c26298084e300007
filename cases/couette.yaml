# Plane Couette flow from rest (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214-226, section 4.1): fluid between
# two plates L = 1e-3 m apart (walls at y = 0 and y = L), periodic along x; at t = 0 the upper plate is started
# impulsively at v0 = 2.5e-5 m/s along x while the lower plate stays fixed; nu = 1e-6 m^2/s, rho = 1000 kg/m^3,
# no gravity and no body force (Reynolds number v0 L / nu = 2.5e-2).
# Reference (series solution, Morris et al. eq. 22):
#   v(y,t) = v0 y/L + sum_n 2 v0/(n pi) (-1)^n sin(n pi y/L) exp(-nu n^2 pi^2 t/L^2)
# Validation: tools/validate (docs/validation.md), profiles at t = 0.0225, 0.045, 0.1125 s and at t = 1 s, where the
# transient is 3e-5 of v0.
#
# Resolution: dx = L/40 (the default resolution of the validation; tools/validate also runs L/10, L/20 and L/80
# with the same layout scaled to the spacing).
# Geometry: the plates are wall_box blocks 3 layers thick (the support 2h = 2.6 dx), whose first layer sits dx/2
# outside the wall face like a tank's. The upper plate is a moving wall (velocity [v0, 0]): its particles move with
# it and wrap around the periodic axis. The period along x is 10 dx = 2.5e-4 m: the flow does not depend on x, and
# the fluid and wall boxes span the period exactly so that the lattice is periodic.
#
# Numerical choices (measured; docs/validation.md), the same as in cases/poiseuille.yaml:
# * kernel: the cubic spline with h = 1.3 dx, whose lattice factor of the viscous operator (book eq. 1-7) is 0.9998.
#   (The viscous term is now divided by the lattice factor, so the default Wendland C2 does as well in the transient;
#   the cubic spline stays so that the refinement study keeps its history.)
# * shifting off (it is on by default): the sliding upper plate gives the concentration gradient of the fluid next
#   to it a wall-normal part that changes as the plate's lattice passes, and the shifted rows destabilise the steady
#   profile: with shifting on the L2 error at t = 1 s is 3.4% at L/40 and 8.5% at L/80 (|v_y| up to 0.56 v0), off
#   0.022% at L/40 (docs/validation.md). A laminar flow on a regular lattice does not need shifting.
# * pressure_solver.atol = 1e-10: the pressure of this flow is zero up to the discretisation; with the default
#   atol = 1e-50 CG + BoomerAMG on this pure-Neumann PPE can stop with DIVERGED_INDEFINITE_PC once the residual
#   reaches its round-off floor (reported as a solver problem); 1e-10 (of the order of the pressure error in Pa)
#   stops the solve before that.
name: couette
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
periodic: [true, false]
domain:
  min: [0.0, -0.5e-3]
  max: [2.5e-4, 1.5e-3]
time:
  end: 1.0
  output_interval: 0.0225
pressure_solver:
  atol: 1.0e-10
shifting:
  enabled: false
geometry:
  - type: wall_box
    group: lower_plate
    min: [0.0, -7.5e-5]
    max: [2.5e-4, 0.0]
  - type: wall_box
    group: upper_plate
    min: [0.0, 1.0e-3]
    max: [2.5e-4, 1.075e-3]
    velocity: [2.5e-5, 0.0]
  - type: fluid_box
    min: [0.0, 0.0]
    max: [2.5e-4, 1.0e-3]
