# 3D dam break after Kleefsman et al. (2005, J. Comput. Phys. 206:363; the SPHERIC benchmark without the obstacle
# box): a water column 1.228 m long, 1 m wide and 0.55 m high against the back wall of a closed tank 3.22 m x 1 m
# x 1 m, released at t = 0; the surge hits the far wall at about t = 0.5 s. At the case's spacing dx = 10 mm it has
# about 0.68 million fluid and 0.5 million wall particles (1.2 million in all): the size the parallel issue starts
# from, a run for many ranks (docs/parallel.md). For a quick look, --set particle_spacing=0.04 gives 12k fluid
# particles.
#
# Probes (wall pressure, Pa) on the far wall 0.1 m and 0.3 m above the floor, as the benchmark's P1 and P3;
# gauges (surface elevation, m) 0.5 m in front of the far wall (the benchmark's H2 region) and in the column.
name: dam_break_3d
dimension: 3
scheme: isph
particle_spacing: 0.01
gravity: [0.0, 0.0, -9.81]
time:
  end: 1.0
  output_interval: 0.05
output:
  probe_interval: 0.005
geometry:
  - type: tank
    min: [0.0, 0.0, 0.0]
    max: [3.22, 1.0, 1.0]
    group: tank
  - type: fluid_box
    min: [0.0, 0.0, 0.0]
    max: [1.228, 1.0, 0.55]
probes:
  - {name: far_0.1, position: [3.22, 0.5, 0.1]}
  - {name: far_0.3, position: [3.22, 0.5, 0.3]}
gauges:
  - {name: far, x: 2.72, y: 0.5}
  - {name: column, x: 0.6, y: 0.5}
