# bad: obstacles as a map, not a sequence
name: obstacles-map
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
obstacles:
  box: { center: [1, 1, 1], size: [0.2, 0.2, 0.2] }
