# arm.urdf as a scene (tests/scene/urdf_arm_test.cpp); arm_serial.yaml is the same arm written out.
name: urdf-arm
arm:
  type: urdf
  urdf: ../tests/data/urdf/arm.urdf
  base_link: base_link
  tip_link: tool0
  base: {xyz: [1, 2, 0.5], rpy: [0, 0, 0.7]}
task_grid: {center: [1, 2], cells: [8, 8], cell_size: 0.25}
graph: {type: lattice, steps: [5, 4, 2, 3]}
start: [0, 0, 0.1, 0]
