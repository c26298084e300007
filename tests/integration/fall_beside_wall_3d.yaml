# The 3D counterpart of fall_beside_wall.yaml: an inviscid block of water (8 x 6 x 8 particles) falling freely
# beside a vertical wall (the face x = 0, three layers thick, reaching two kernel supports past the block across y
# and far below it), with no floor and collisions off. With no pressure anywhere, every particle must fall at g,
# the column next to the wall as well. tests/integration/check_run.py fall checks it.
name: fall_beside_wall_3d
dimension: 3
particle_spacing: 0.02
gravity: [0.0, 0.0, -9.81]
fluid: {viscosity: 0.0}
time: {end: 0.2, output_interval: 0.05}
collision: {enabled: false}
domain: {min: [-0.1, -0.2, -0.6], max: [0.3, 0.32, 0.7]}
geometry:
  - {type: wall_box, min: [-0.06, -0.12, -0.5], max: [0.0, 0.24, 0.6]}
  - {type: fluid_box, min: [0.0, 0.0, 0.3], max: [0.16, 0.12, 0.46]}
