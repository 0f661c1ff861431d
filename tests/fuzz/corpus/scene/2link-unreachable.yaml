# The thesis's 2-link arm (ch. 7.4.6) with its goal walled in: four boxes rising out of the arm's
# plane enclose the goal cell, so every arm solution of the goal has a link through a wall. The
# planners check the goal configurations before they move (as OMPL checks a goal state): all of
# them collide, so `plan` answers unreachable: true with 0 moves after 11 state checks. The
# exploration case -- a free goal that no path reaches -- is 2link-unreachable-wall.yaml.
name: 2link-unreachable
description: >
  Thesis 2-link planar arm (a1 = a2 = 5, joint limits +-2pi/3), 20 x 20 task grid; the goal
  (6.5, 4.5) lies inside a closed square pen of four walls, one box on the way.
arm:
  type: planar
  links:
    - {length: 5, limits: [-2.0943951023931957, 2.0943951023931957], geometry: [{type: capsule, radius: 0.2}]}
    - {length: 5, limits: [-2.0943951023931957, 2.0943951023931957], geometry: [{type: capsule, radius: 0.2}]}
obstacles:
  # the pen: outer square 3 x 3 m centred on the goal, walls 0.4 m thick, 2 m high
  - {type: box, name: pen_south, size: [3.0, 0.4, 2.0], xyz: [6.5, 3.2, 0]}
  - {type: box, name: pen_north, size: [3.0, 0.4, 2.0], xyz: [6.5, 5.8, 0]}
  - {type: box, name: pen_west, size: [0.4, 3.0, 2.0], xyz: [5.2, 4.5, 0]}
  - {type: box, name: pen_east, size: [0.4, 3.0, 2.0], xyz: [7.8, 4.5, 0]}
  - {type: box, name: crate, size: [1.5, 1.5, 2.0], xyz: [-2.5, -7.0, 0]}
task_grid:
  center: [0, 0]
  cells: [20, 20]
  cell_size: 1
graph:
  type: sheets
motion:
  resolution: 0.02
start: [-1.2, 1.0]
goal:
  point: [6.5, 4.5]
