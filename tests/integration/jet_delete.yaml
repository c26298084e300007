# A jet leaving an open tank (tests/integration/CMakeLists.txt, test "deletion"): a slab of water 0.1 m thick,
# 0.15 m above the floor of a tank 0.2 m wide and 0.35 m high with an open top, thrown upwards at 4 m/s, in a
# domain whose top (y = 0.4 m) it crosses. (The slab starts clear of the floor: water resting on the floor and
# thrown upwards is held there by the tension of the incompressible PPE, as it would be without cavitation.) With domain.outside: delete, the particles that leave are deleted, so the number of PPE unknowns
# shrinks during the run (the PressureSolver's change-of-size path).
name: jet_delete
dimension: 2
particle_spacing: 0.01
time:
  end: 0.3
  output_interval: 0.05
domain:
  min: [-0.05, -0.05]
  max: [0.25, 0.4]
  outside: delete
geometry:
  - type: tank
    min: [0.0, 0.0]
    max: [0.2, 0.35]
    open_top: true
  - type: fluid_box
    min: [0.0, 0.15]
    max: [0.2, 0.25]
    velocity: [0.0, 4.0]
probes:
  - name: bottom
    position: [0.1, 0.0]
