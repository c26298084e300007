# Dam break onto a thin layer of still water: a bore (book section 7.2; the wet-bed experiments of Janosi et al.
# 2004, Exp. Fluids 37:219-229). A column h0 = 0.15 m high and 0.38 m long is released at t = 0 into a tank whose
# floor is covered by h1 = 0.018 m of still water (h1/h0 = 0.12). Reference: the shallow-water (Stoker 1957)
# solution of the wet-bed dam break, a rarefaction into the reservoir and a bore of depth h2 = 0.0634 m moving at
# S = 1.186 m/s (tools/validation/waves.py solves for h2 and S); it holds while the rarefaction reflected from the
# back wall (from t = x_dam / sqrt(g h0) = 0.31 s) has not caught up with the bore, and once the initial vertical
# release has become a shallow flow (a few sqrt(h0/g) = 0.12 s).
# The bore front is tracked by gauges b050..b240 every 0.1 m on the bed: the front passes a gauge when its
# elevation first exceeds (h1 + h2)/2; tools/validate plots x_front(t) against x_dam + S t.
#
# Resolution: dx = 3.6 mm, five particle layers in the bed; the column is 106 x 37 particles on top of the bed
# (0.3816 m long, surface at 0.1512 m; 7,800 fluid particles).
name: bore
dimension: 2
particle_spacing: 0.0036
time:
  end: 1.5
  output_interval: 0.05
output:
  probe_interval: 0.005
geometry:
  - type: tank
    group: tank
    min: [0.0, 0.0]
    max: [2.52, 0.4]
    open_top: true
  - type: fluid_box
    min: [0.0, 0.0]
    max: [2.52, 0.018]
  - type: fluid_box
    min: [0.0, 0.018]
    max: [0.3816, 0.1512]
gauges:
  - {name: b050, x: 0.50}
  - {name: b060, x: 0.60}
  - {name: b070, x: 0.70}
  - {name: b080, x: 0.80}
  - {name: b090, x: 0.90}
  - {name: b100, x: 1.00}
  - {name: b110, x: 1.10}
  - {name: b120, x: 1.20}
  - {name: b130, x: 1.30}
  - {name: b140, x: 1.40}
  - {name: b150, x: 1.50}
  - {name: b160, x: 1.60}
  - {name: b170, x: 1.70}
  - {name: b180, x: 1.80}
  - {name: b190, x: 1.90}
  - {name: b200, x: 2.00}
  - {name: b210, x: 2.10}
  - {name: b220, x: 2.20}
  - {name: b230, x: 2.30}
  - {name: b240, x: 2.40}
