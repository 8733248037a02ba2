# bad: a mesh vertex that is not a finite number
name: mesh-nan-vertex
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
obstacles:
  - mesh: { file: meshes/nan_vertex.obj }
