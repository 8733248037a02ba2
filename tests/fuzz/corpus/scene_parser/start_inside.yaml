name: inside
start: { position: [4, 0, 1.5] }
goal: { position: [4, 0, 1.5] }
bounds: { min: [4, 0, 1], max: [12, 6, 4] }
obstacles:
  - box: { center: [4, 0, 1.5], size: [0.2, 4, 3] }
