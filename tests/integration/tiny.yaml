# A tiny case for the hostile-input tests (hostile_input.sh, refused_keeps_output.sh): 50 fluid particles, two steps,
# one probe; a run takes about a second.
name: tiny
particle_spacing: 0.05
time: {end: 0.02, output_interval: 0.01}
geometry:
  - {type: tank, min: [0, 0], max: [0.5, 0.5]}
  - {type: fluid_box, min: [0, 0], max: [0.5, 0.25]}
probes:
  - {name: p1, position: [0.25, 0.1]}
