# Sloshing in a rectangular tank, free decay (book section 7.3; linear theory e.g. Faltinsen & Timokha 2009,
# "Sloshing", ch. 4): tank L = 1.0 m long, fill depth h = 0.3 m. Natural frequencies omega_n^2 = g (n pi / L)
# tanh(n pi h / L); omega_1 = 4.764 rad/s, T_1 = 1.319 s. The tank sways harmonically, x = A sin(omega t), with
# A = 3 mm at omega = 0.95 omega_1 (period 1.3884 s), ramped up over one period; the motion stops after
# t = 6.942 s (five forcing periods), fading out over one period, and the tank then stands still, so the water
# sloshes freely at its natural frequency. Gauges (in the tank's frame) near both end walls.
# Validation: tools/validate (docs/validation.md) fits a damped harmonic to the anti-symmetric gauge signal
# (eta(w0) - eta(w1))/2 (the first mode; the symmetric modes cancel) after the tank has stopped, and compares its
# frequency with omega_1 (target: within 2%).
#
# Resolution: dx = 1/150 m, 45 particles per depth (6,750 fluid particles), about 2 minutes on one core. Measured
# while setting the case up: at dx = 5 mm (12,000 particles, 6 minutes) the free-decay frequency was 1.0% below
# omega_1, at 1/150 m 1.5% below, so the error shrinks with resolution.
name: sloshing
dimension: 2
particle_spacing: 0.006666666666667
time:
  end: 20.0
  output_interval: 0.1
output:
  probe_interval: 0.01
geometry:
  - type: tank
    group: tank
    min: [0.0, 0.0]
    max: [1.0, 0.6]
    motion: {type: sinusoidal, amplitude: [0.003, 0.0], period: 1.38842, ramp: 1.38842, stop: 6.9421}
  - type: fluid_box
    min: [0.0, 0.0]
    max: [1.0, 0.3]
gauges:
  - {name: w0, x: 0.01, group: tank}
  - {name: w1, x: 0.99, group: tank}
  - {name: mid, x: 0.5, group: tank}
