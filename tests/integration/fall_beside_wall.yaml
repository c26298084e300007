# An inviscid block of water falling freely beside a vertical wall, with no floor and collisions off: with no
# pressure anywhere, every particle must fall at g, the column next to the wall as well (the ISPH-core issue:
# the first version held that column back at 0.75 g). tests/integration/check_run.py fall checks it.
name: fall_beside_wall
dimension: 2
particle_spacing: 0.01
fluid: {viscosity: 0.0}
time: {end: 0.2, output_interval: 0.05}
collision: {enabled: false}
domain: {min: [-0.1, -0.6], max: [0.4, 0.7]}
geometry:
  - {type: wall_box, min: [-0.04, -0.5], max: [0.0, 0.6]}
  - {type: fluid_box, min: [0.0, 0.3], max: [0.2, 0.5]}
