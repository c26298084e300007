# Violent sloshing at resonance (book section 7.3): the tank of cases/sloshing.yaml (L = 1.0 m, fill h = 0.3 m,
# omega_1 = 4.764 rad/s, T_1 = 1.319 s), now closed by a lid at 0.6 m and swayed at omega_1 with amplitude
# A = 30 mm (3% of L), ramped up over one period. The response grows until the waves break, run up the end walls
# and hit the lid. Pressure probes on the left wall (in the tank's frame) at heights 0.05 m, 0.15 m and at the
# still-water level 0.3 m, and on the lid near the left wall; gauges near both walls.
# Validation: tools/validate (docs/validation.md) plots the probe pressures and wall run-up and reports the peak
# pressures; there is no analytic reference for the impacts.
#
# Resolution: dx = 10 mm (3,000 fluid particles).
name: sloshing_violent
dimension: 2
particle_spacing: 0.01
time:
  end: 8.0
  output_interval: 0.05
output:
  probe_interval: 0.005
geometry:
  - type: tank
    group: tank
    min: [0.0, 0.0]
    max: [1.0, 0.6]
    motion: {type: sinusoidal, amplitude: [0.03, 0.0], period: 1.31894, ramp: 1.31894}
  - type: fluid_box
    min: [0.0, 0.0]
    max: [1.0, 0.3]
probes:
  - {name: p_low, position: [0.0, 0.05], group: tank}
  - {name: p_mid, position: [0.0, 0.15], group: tank}
  - {name: p_swl, position: [0.0, 0.3], group: tank}
  - {name: p_lid, position: [0.05, 0.6], group: tank}
gauges:
  - {name: w0, x: 0.01, group: tank}
  - {name: w1, x: 0.99, group: tank}
