# arm.urdf writte- {name: elbow, type: revolute, axis: [0, 1, 0], origi [0, 1, 0], origin: {xyz: [0.5, 0, 0], rpy: [0.2, -0.1, 0.4]},
  ,     continuous: true}
    - {name: slide, type: prismatic, axis: [0, 0, 1],
       origin: {xyz: [0.3, 0, 0.05], rpy: [1.5707963267948966, 0, 0]}, limits: [0, 0.2]}
    - {name: twist, type: revolute, axis: [0.3, 0.4, 0.5], origin: {xyz: [0, 0, 0.1]}, limits: [-1, 1]}
  tool: {xyz: [0, 0, 0.15], rpy: [0, 0.5, 0]}
task_grid: {center: [1, 2], cells: [8, 8], cell_size: 0.25}
graph: {type: lattice, steps: [5, 4, 2, 3]}
start: [0, 0, 0.1, 0]
