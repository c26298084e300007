# A progressive wave in a periodic flume, the wavemaker's wave without the paddle and the beach: one wavelength
# L = 2 m (k = pi 1/m) over a flat bed, still depth d = 0.5 m (kd = 1.571), height H = 0.05 m, started from linear
# (Airy) theory: surface eta = (H/2) cos(k x) and the particles' velocities of a wave travelling towards +x
# (`surface_wave.progressive`). Linear theory: omega^2 = g k tanh(k d), T = 1.1817 s, phase speed 1.692 m/s; the
# viscous decay of the amplitude, 2 nu k^2 = 2e-5 1/s, is negligible over the run, so a wave that loses height
# measures the scheme's numerical damping. Eight gauges an eighth of a wavelength apart give the wave's complex
# amplitude at every sample (tools/validation/progressive_wave.py): its modulus (height) and its phase (speed).
#
# Resolution: dx = 1/60 m as in cases/wavemaker.yaml (30 particles per depth, 3 per wave height, 120 per
# wavelength; 3,600 fluid particles).
name: progressive_wave
dimension: 2
particle_spacing: 0.016666666666667
periodic: [true, false]
domain:
  min: [0.0, -0.1]
  max: [2.0, 1.0]
time:
  end: 12.0
  output_interval: 0.5
output:
  probe_interval: 0.01
geometry:
  - type: wall_box
    group: bed
    min: [0.0, -0.05]
    max: [2.0, 0.0]
  - type: fluid_box
    min: [0.0, 0.0]
    max: [2.0, 0.5]
    surface_wave: {amplitude: 0.025, wavelength: 2.0, progressive: true}
gauges:
  - {name: e0, x: 0.0}
  - {name: e1, x: 0.25}
  - {name: e2, x: 0.5}
  - {name: e3, x: 0.75}
  - {name: e4, x: 1.0}
  - {name: e5, x: 1.25}
  - {name: e6, x: 1.5}
  - {name: e7, x: 1.75}
