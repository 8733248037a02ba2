name: free
start: { position: [0, 0, 1.5] }
goal: { position: [8, 0, 1.5] }
bounds: { min: [-2, -6, 0], max: [12, 6, 4] }
time_limit: 120
obstacles:
  - sphere: { center: [4, 3, 1.5], radius: 0.5 }
