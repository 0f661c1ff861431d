# planar3.urdf among two boxes: `sensorplan plan --scene tests/data/urdf/planar3.yaml` (lattice, 13^3
# vertices, self-collision on with planar3.srdf's disabled pair).
name: urdf-planar3
arm:
  type: urdf
  urdf: ../tests/data/urdf/planar3.urdf
  srdf: ../tests/data/urdf/planar3.srdf
  base_link: base_link
  tip_link: tool
  self_collision: true
obstacles:
  - {type: box, name: block, size: [0.6, 0.6, 1], xyz: [1.8, 1.2, 0]}
  - {type: box, name: wall, size: [0.3, 1.5, 1], xyz: [-1.8, -0.5, 0]}
task_grid: {center: [0, 0], cells: [14, 14], cell_size: 0.5, z: 0, height_tolerance: 0.1}
graph: {type: lattice, steps: 13}
start: [0, 0, 0]
goal: {point: [-1.2, 1.6]}
