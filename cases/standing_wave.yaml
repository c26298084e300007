# Standing wave in a closed-end tank: length 2 m, still depth 1 m, initial surface 0.1 cos(pi x) (the first mode,
# k = pi/m, kH = pi), fluid at rest. Reference (linear theory): omega^2 = g k tanh(k H), T = 1.134 s, and viscous
# amplitude decay exp(-2 nu k^2 t) (Lamb). Gauges at both walls and at mid-tank, all antinodes of cos(pi x).
# Validation: tools/validate (docs/validation.md) measures the period and the amplitudes of the first three periods
# at the gauge x0.
# Resolution: dx = 0.01 m (100 particles per depth, 10 per amplitude). At dx = 0.02 m the period is as close to
# linear theory, but the wave loses about 8% of its amplitude per period to numerical damping (measured from the
# wave energy); at dx = 0.01 m the loss is below 1% over three periods (docs/validation.md has the number).
name: standing_wave
dimension: 2
particle_spacing: 0.01
fluid:
  density: 1000.0
  viscosity: 1.0e-6
time:
  end: 4.0
  output_interval: 0.1
geometry:
  - type: tank
    min: [0.0, 0.0]
    max: [2.0, 1.4]
    open_top: true
    group: tank
  - type: fluid_box
    min: [0.0, 0.0]
    max: [2.0, 1.0]
    surface_wave: {amplitude: 0.1, wavelength: 2.0}
gauges:
  - {name: x0, x: 0.0}
  - {name: x1, x: 1.0}
  - {name: x2, x: 2.0}
output:
  probe_interval: 0.01
