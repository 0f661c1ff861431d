# A 6-DOF serial arm (an industrial arm in the style of a UR5: pan, shoulder, elbow, three wrist
# joints) standing on a table in a mesh work cell (meshes/workcell.obj: the table, two 2 m pillars and
# a three-board shelf between them) wipes the table top around a parts bin. Its graph is a joint
# lattice (the OMPL planners' graph); the tool roll stays at its start value (1 step).
name: workcell-6dof
description: >
  6-DOF serial arm on a table in the workcell.obj mesh (pillars, shelf boards), a parts bin on the
  table; 12 x 8 grid of 0.1 m cells over the table top, tool within 0.1 m of z = 0.88; joint lattice
  of 14 x 8 x 10 x 5 x 1 x 1 vertices (the wrist_2 and wrist_3 joints held).
arm:
  type: serial
  base: {xyz: [0, -0.15, 0.75]}     # on the table top, towards its front edge
  joints:
    - {name: shoulder_pan, axis: [0, 0, 1], origin: {xyz: [0, 0, 0.10]}, limits: [-2.6, 2.6],
       geometry: [{type: capsule, radius: 0.06}]}
    - {name: shoulder_lift, axis: [0, 1, 0], origin: {xyz: [0, 0, 0.10]}, limits: [-2.0, 2.0],
       geometry: [{type: capsule, radius: 0.05}]}
    - {name: elbow, axis: [0, 1, 0], origin: {xyz: [0, 0, 0.42]}, limits: [-2.6, 2.6],
       geometry: [{type: capsule, radius: 0.045}]}
    - {name: wrist_1, axis: [0, 1, 0], origin: {xyz: [0, 0, 0.38]}, limits: [-2.0, 2.0],
       geometry: [{type: capsule, radius: 0.04}]}
    - {name: wrist_2, axis: [0, 0, 1], origin: {xyz: [0, 0, 0.10]}, limits: [-1.6, 1.6],
       geometry: [{type: capsule, radius: 0.04}]}
    - {name: wrist_3, axis: [0, 1, 0], origin: {xyz: [0, 0, 0.08]}, limits: [-3.1, 3.1],
       geometry: [{type: capsule, radius: 0.035}, {type: sphere, name: wiper, radius: 0.05, xyz: [0, 0, 0.10]}]}
  tool: {xyz: [0, 0, 0.10]}
obstacles:
  - {type: mesh, name: workcell, file: meshes/workcell.obj}
  - {type: box, name: parts_bin, size: [0.25, 0.2, 0.15], xyz: [0.3, 0.1, 0.825]}
task_grid:
  origin: [-0.6, -0.4]     # the table top
  cells: [12, 8]
  cell_size: 0.1
  z: 0.88
  height_tolerance: 0.1
graph:
  type: lattice
  steps: [14, 8, 10, 5, 1, 1]
motion:
  resolution: 0.05
start: [0, 0, 0, 0, 0, 0]
goal:
  point: [0.35, 0.25]      # behind the parts bin
