base: &b {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}
arm:
  type: planar
  links: [*b, *b, *b, *b, *b, *b, *b, *b]
obstacles:
  - {type: box, name: block, size: [1e308, -1, .nan], xyz: [7, 0, 0]}
  - {type: mesh, name: m, file: /dev/zero}
  - {type: mesh, name: m2, file: meshes/, scale: [0, 1, 1]}
task_grid: {center: [0, 0], cells: [2147483647, 2147483647], cell_size: 1e-300}
graph: {type: sheets}
motion: {resolution: 1e-5}
start: [.inf, -.inf]
goal: {point: [!!binary "AAAA", 6.5]}
