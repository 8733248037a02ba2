# bad: a start heading of length 0
name: zero-heading
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1], heading: [0, 0, 0] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
