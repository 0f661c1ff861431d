# The ch. 3.4 laboratory experiment: a SCARA arm with a spherical end-effector explores a floor among
# partially filled plastic buckets. As in the thesis only the end-effector touches anything (the links
# pass above the buckets, so only the tool has a geometry). The quill holds the tool 10 cm above the
# floor and the wrist stays put, so the graph is the 2-link double sheet of theta1 and theta2 (ch. 4.3).
name: scara-buckets
description: >
  SCARA (a1 = 0.50 m, a2 = 0.40 m) with a 4 cm spherical tool 0.10 m above the floor among four
  buckets (meshes/bucket.stl at 0.8 scale: 0.2 m high, rim radius 0.12 m) on an 18 x 18 grid of
  0.1 m cells.
arm:
  type: scara
  base: {xyz: [0, 0, 0.55]}
  links:
    - {name: upper_arm, length: 0.50, limits: [-2.2, 2.2]}
    - {name: forearm, length: 0.40, limits: [-2.6, 2.6]}
    - {name: quill, limits: [-0.45, 0.0]}      # m along +z from the end of the forearm
    - {name: tool, continuous: true, geometry: [{type: sphere, name: tool_ball, radius: 0.04}]}
obstacles:
  - {type: mesh, name: bucket_a, file: meshes/bucket.stl, scale: 0.8, xyz: [0.45, 0.25, 0]}
  - {type: mesh, name: bucket_b, file: meshes/bucket.stl, scale: 0.8, xyz: [-0.20, 0.68, 0]}
  - {type: mesh, name: bucket_c, file: meshes/bucket.stl, scale: 0.8, xyz: [0.55, -0.50, 0]}
  - {type: mesh, name: bucket_d, file: meshes/bucket.stl, scale: 0.8, xyz: [-0.42, -0.30, 0]}
  - {type: box, name: floor, size: [2.0, 2.0, 0.02], xyz: [0, 0, -0.01]}
task_grid:
  center: [0, 0]
  cells: [18, 18]
  cell_size: 0.1
  z: 0.10                 # the tool height; the quill is held there
  height_tolerance: 0.01
graph:
  type: sheets
motion:
  resolution: 0.01        # rad (theta1, theta2) or m (quill): at most 9 mm of tool travel per check
start: [2.0, 0.9, -0.45, 0]
goal:
  point: [-0.25, -0.45]   # behind bucket d, as seen from the start
