name: garbage
start: { position: [0, 0, 1.5] }
goal: { position: [8, 0, 1.5] }
bounds: { min: [-2, -6, 0], max: [12, 6, 4] }
obstacles:
  - mesh: { file: meshes/garbage.stl }
  - mesh: { file: meshes/no_triangles.obj }
