# bad: a fault probability above 1
name: fault-probability
sensor: { resolution_deg: 12, range: 4, faults: { nan: 1.5 } }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
