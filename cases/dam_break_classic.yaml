# Classic 2D dam break, the time-to-solution benchmark of docs/benchmarks.md (`tools/bench --classic`).
#
# A water column 1 m wide and 2 m high (aspect ratio H/L = 2, as in Martin & Moyce 1952, Phil. Trans. R. Soc. A
# 244, and Koshizuka & Oka 1996, Nucl. Sci. Eng. 123) stands against the left wall of a tank 4 m wide and is
# released at t = 0. It is the setup of PySPH's dam_break_2d example (column 1 m x 2 m, container 4 m x 4 m), and
# the one used for the time-to-solution comparison in docs/benchmarks.md: spacing dx = 0.01 m gives 100 x 200 =
# 20000 fluid particles, and the run goes to t = 1 s, when the surge has hit the right wall (at about t = 0.6 s)
# and runs up it.
#
# Tank: interior [0, 4] x [0, 4] with a lid at 4 m, high enough that the run-up does not reach it by t = 1 s;
# 3 wall layers (the Wendland C2 support 2h = 2.6 dx, rounded up), 4836 wall particles at dx = 0.01 m.
#
# Probes (wall pressure, Pa): `left_floor` at the foot of the left wall (hydrostatic rho g H = 19620 Pa at the
# start), `right_0.1` and `right_0.3` on the right wall 0.1 m and 0.3 m above the floor (the surge impact).
# Gauges (surface elevation, m): `column` 5 cm from the left wall (the residual column height H(t) of Martin &
# Moyce), `mid` at the tank centre and `right` 5 cm from the right wall (the run-up). Probes and gauges are sampled
# every 5 ms; frames are written every 0.05 s (21 frames), which is a realistic output load for a time-to-solution
# run.
#
# Martin & Moyce's measurements in dimensionless form (front position x/L against t sqrt(2 g / L), column height
# H(t)/(2L)) can be compared with gauges.csv and the frames; with L = 1 m, t sqrt(2 g / L) = 4.43 t.
name: dam_break_classic
dimension: 2
scheme: isph
particle_spacing: 0.01
kernel:
  type: wendland_c2
  h_over_dx: 1.3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
gravity: [0.0, -9.81]
time:
  end: 1.0
  output_interval: 0.05
  cfl: 0.25
output:
  frames: true
  probe_interval: 0.005
geometry:
  - type: tank
    min: [0.0, 0.0]
    max: [4.0, 4.0]
    group: tank
  - type: fluid_box
    min: [0.0, 0.0]
    max: [1.0, 2.0]
probes:
  - {name: left_floor, position: [0.0, 0.0]}
  - {name: right_0.1, position: [4.0, 0.1]}
  - {name: right_0.3, position: [4.0, 0.3]}
gauges:
  - {name: column, x: 0.05}
  - {name: mid, x: 2.0}
  - {name: right, x: 3.95}
