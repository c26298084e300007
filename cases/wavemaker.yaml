# Regular waves from a piston wavemaker in a flume (book section 4.4; Biesel's transfer function, e.g. Dean &
# Dalrymple 1991, "Water wave mechanics for engineers and scientists", ch. 6): still depth h = 0.5 m, target
# wave height H = 0.05 m, period T = 1.2 s. Linear theory: omega^2 = g k tanh(k h) gives k = 3.067 1/m (wavelength
# 2.048 m, kh = 1.53, phase speed 1.71 m/s, group speed 1.10 m/s); the piston stroke S = H (sinh 2kh + 2kh) /
# (2 (cosh 2kh - 1)) = 0.0353 m. The paddle (wall_box group `paddle`, face at x = 0) is ramped up over two periods.
# Gauges g2, g3, g4 stand 2, 3 and 4 wavelengths from the paddle; g0 next to it. A 1:8 beach (a wall_polyline that
# is also the flume floor) from x = 9 m, 0.8 m past g4, absorbs the waves by breaking.
# Validation: tools/validate (docs/validation.md) measures the wave height (mean zero-crossing height) and period
# at g2..g4 in a window of three periods after the front of the steady wave train, against H and T.
#
# Resolution: dx = 1/60 m, 30 particles per depth, 3 per wave height, 123 per wavelength (19,700 fluid
# particles). Waves of 2-5 particles' height lose height as they travel (numerical damping, see
# docs/validation.md): the measured heights say how much.
name: wavemaker
dimension: 2
particle_spacing: 0.016666666666667
time:
  end: 15.0
  output_interval: 0.25
output:
  probe_interval: 0.02
geometry:
  - type: wall_box
    group: paddle
    min: [-0.05, 0.0]
    max: [0.0, 0.8]
    motion: {type: piston, wave_height: 0.05, period: 1.2, depth: 0.5}
  - type: wall_polyline
    group: flume
    # floor from behind the paddle's stroke, then the 1:8 beach up to 0.8 m; solid on the right (below)
    points: [[-0.3, 0.0], [9.0, 0.0], [15.4, 0.8]]
    side: right
  - type: fluid_box
    min: [0.0, 0.0]
    max: [13.0, 0.5]
gauges:
  - {name: g0, x: 0.5}
  - {name: g2, x: 4.097}
  - {name: g3, x: 6.145}
  - {name: g4, x: 8.193}
