# bad: the start outside the bounds
name: start-outside
sensor: { resolution_deg: 12, range: 4 }
start: { position: [-5, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
