# bad: bounds.max below bounds.min on z
name: inverted-bounds
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 2], max: [3, 2, 0] }
