name: mesh
start: { position: [0, 0, 1.5] }
goal: { position: [5, 0, 1.5] }
bounds: { min: [-2, -6, 0], max: [12, 6, 4] }
obstacles:
  - mesh: { file: meshes/cube.obj, scale: 2.0, position: [3, 0, 1], rpy_deg: [0, 0, 45] }
  - mesh: { file: meshes/tetrahedron.stl, position: [3, 3, 1] }
