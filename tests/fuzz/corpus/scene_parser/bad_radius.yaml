name: bad
start: { position: [0, 0, 1.5] }
goal: { position: [8, 0, 1.5] }
bounds: { min: [-2, -6, 0], max: [12, 6, 4] }
obstacles:
  - sphere: { center: [3, 3, 1], radius: -0.4 }
