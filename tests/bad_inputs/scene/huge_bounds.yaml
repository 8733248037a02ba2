# bad: bounds beyond the scenes' limit (OMPL's state space failed on them)
name: bounds-huge
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1e308, -2, 0], max: [1e308, 2, 2] }
