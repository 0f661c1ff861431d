# Wipe the table: the published UR5 (published/example-robot-data, BSD, see LICENSE) standing on a table,
# a sponge fixed to its tool flange (tool0, whose z axis points out of the flange). The sponge's underside
# (the tool's tip) is the task point; a goal is a pose (the sponge at a point, pointing down within
# 0.1 rad) and `cover` counts a cell cleaned only with the sponge level (cover.orientation).
# The wrists are held (wrist_2 at -pi/2, wrist_3 at 0): the sponge points down exactly when
# shoulder_lift + elbow + wrist_1 = -pi/2, which the lattice's pi/12 spacing hits.
name: ur5-wipe-table
description: >
  The published UR5 with a sponge tool on tool0, on the table it wipes (base and sponge allowed to touch
  it) beside a mug; lattice 25 x 13 x 25 x 25 (wrists held); pose goal with the sponge pointing down.
arm:
  type: urdf
  urdf: published/example-robot-data/robots/ur_description/urdf/ur5_joint_limited_robot.urdf
  base_link: base_link
  tip_link: tool0
  tool:
    name: sponge
    tip: [0, 0, 0.065]               # the sponge's underside, in the tool frame (tool0's)
    geometry:
      - {type: cylinder, name: holder, radius: 0.03, length: 0.03, xyz: [0, 0, 0.015]}
      - {type: box, name: sponge, size: [0.12, 0.08, 0.035], xyz: [0, 0, 0.0475]}
obstacles:
  - {type: box, name: table, size: [1.6, 1.2, 0.05], xyz: [0, 0, -0.025]}
  - {type: cylinder, name: mug, radius: 0.045, length: 0.1, xyz: [0.45, -0.3, 0.05]}
allowed_contacts: [[base_link, table], [sponge, table]]
task_grid: {origin: [0.2, -0.4], cells: [5, 8], cell_size: 0.1, z: 0.0, height_tolerance: 0.03}
graph:
  type: lattice
  anchor: start
  steps: [25, 13, 25, 25, 1, 1]
motion: {resolution: 0.05}
start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]
cover: {orientation: {axis: [0, 0, -1]}, tolerance: {angle: 0.1}}
goal:
  point: [0.45, 0.2]
  orientation: {axis: [0, 0, -1]}
  tolerance: {angle: 0.1}
