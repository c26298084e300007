# The standing wave of cases/standing_wave.yaml in 3D: a tank 2 m long, still depth 1 m, initial surface
# 0.1 cos(pi x) uniform across y, fluid at rest, at dx = 0.02 m (50 particles per depth, 30 000 fluid particles).
# The tank is a slice 0.12 m (6 dx) wide with walls on both sides, so the flow is the 2D one and the check is the 2D
# one (tests/integration/check_validation.py standing_wave: the period at the wall gauge x0 against second-order
# theory); the 3D free surface, walls and pressure solve are what is tested. Gauges at both end walls and at
# mid-tank, on the centre line. (At dx = 0.04 m the period is +2.11% of second-order theory, as the 2D tank's
# +1.86% at that dx: tests/integration/CMakeLists.txt.)
name: standing_wave_3d
dimension: 3
particle_spacing: 0.02
gravity: [0.0, 0.0, -9.81]
fluid:
  density: 1000.0
  viscosity: 1.0e-6
time:
  end: 3.5
  output_interval: 0.1
geometry:
  - type: tank
    min: [0.0, 0.0, 0.0]
    max: [2.0, 0.12, 1.4]
    open_top: true
    group: tank
  - type: fluid_box
    min: [0.0, 0.0, 0.0]
    max: [2.0, 0.12, 1.0]
    surface_wave: {amplitude: 0.1, wavelength: 2.0}
gauges:
  - {name: x0, x: 0.0, y: 0.06}
  - {name: x1, x: 1.0, y: 0.06}
  - {name: x2, x: 2.0, y: 0.06}
output:
  probe_interval: 0.01
