# 3D dam break with an obstacle: SPHERIC benchmark Test 2, the MARIN experiment of Kleefsman et al. (2005,
# J. Comput. Phys. 206:363-393). A tank 3.22 m long (x), 1 m wide (y) and 1 m high (z); a water column 1.228 m long,
# the full width and 0.55 m deep at the +x end (x = 1.992 to 3.22 m), released at t = 0, runs towards -x and hits a
# box 0.161 m x 0.403 m x 0.161 m standing on the floor, centred across the width (x = 0.6635 to 0.8245 m,
# y = 0.2985 to 0.7015 m); its face at x = 0.8245 m meets the water at about t = 0.46 s (P1 wet, at dx = 0.04).
#
# Top: closed (a lid at z = 1 m). The water stays well below 1 m except for the splash up the -x wall after the
# surge; a lid keeps such a splash in the tank, where with an open top a particle thrown above the computed domain
# box would stop the run (domain.outside: stop).
#
# Pressure probes (Pa): P1..P4 on the obstacle's front face x = 0.8245 m at heights z = 0.021, 0.061, 0.101 and
# 0.141 m, P5..P8 on its top face z = 0.161 m at x = 0.8035, 0.7635, 0.7235 and 0.6835 m; all at y = 0.471 m, the
# y the benchmark gives (so P5..P8 are on the same line across the box as P1..P4, 0.029 m off its centre line).
# A probe on a wall face averages the fluid within a kernel support (2.6 dx) of it (docs/case-files.md, probes): the
# fluid in front of the face or above the top, and for P4 and P5, less than a support from the front-top edge, both.
# Gauges (surface elevation, m) H1..H4 at x = 0.496, 0.992, 1.488 and 2.638 m, y = 0.5 m: H1 behind the obstacle,
# H4 in the reservoir. The obstacle is its own wall group, so forces.csv has obstacle_fx.
# tools/plot_dam_break_3d.py plots the signals and prints the peaks.
#
# Resolution. The fluid lattice fills whole cells from the box's min corner, so where 1.228 m or 0.55 m is not a
# multiple of dx the column is a little smaller (the rest left empty on the max side, docs/case-files.md):
#   dx = 0.04 m:   30 x 25 x 13 =   9,750 fluid particles (column 1.20 x 1.0 x 0.52 m),  33,142 wall
#   dx = 0.02 m:   61 x 50 x 27 =  82,350 fluid particles (column 1.22 x 1.0 x 0.54 m), 122,492 wall (the default)
#   dx = 0.01 m: 122 x 100 x 55 = 671,000 fluid particles (column 1.22 x 1.0 x 0.55 m), 475,648 wall
# The default dx = 0.02 m runs on a workstation; dx = 0.01 m is the size for many MPI ranks (docs/parallel.md);
# tools/benchmarks/parallel.py runs this case at dx = 0.02 m.
name: dam_break_3d
dimension: 3
scheme: isph
particle_spacing: 0.02
gravity: [0.0, 0.0, -9.81]
time:
  end: 6.0
  output_interval: 0.02
output:
  probe_interval: 0.001
geometry:
  - type: tank
    min: [0.0, 0.0, 0.0]
    max: [3.22, 1.0, 1.0]
    group: tank
  - type: wall_box
    min: [0.6635, 0.2985, 0.0]
    max: [0.8245, 0.7015, 0.161]
    group: obstacle
  - type: fluid_box
    min: [1.992, 0.0, 0.0]
    max: [3.22, 1.0, 0.55]
probes:
  - {name: p1, position: [0.8245, 0.471, 0.021]}
  - {name: p2, position: [0.8245, 0.471, 0.061]}
  - {name: p3, position: [0.8245, 0.471, 0.101]}
  - {name: p4, position: [0.8245, 0.471, 0.141]}
  - {name: p5, position: [0.8035, 0.471, 0.161]}
  - {name: p6, position: [0.7635, 0.471, 0.161]}
  - {name: p7, position: [0.7235, 0.471, 0.161]}
  - {name: p8, position: [0.6835, 0.471, 0.161]}
# The gauges read the top of the water standing on the floor (mode column): the jet thrown up by the obstacle
# passes over H1, and the default reading (the highest surface on the line) reported that splash as the water
# height (docs/dam_break_3d.md). h1_top is H1 read that way, for comparison.
gauges:
  - {name: h1, x: 0.496, y: 0.5, mode: column}
  - {name: h2, x: 0.992, y: 0.5, mode: column}
  - {name: h3, x: 1.488, y: 0.5, mode: column}
  - {name: h4, x: 2.638, y: 0.5, mode: column}
  - {name: h1_top, x: 0.496, y: 0.5, mode: top}
