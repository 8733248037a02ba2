# bad: a fault kind that does not exist
name: fault-kind
sensor: { resolution_deg: 12, range: 4, faults: { ghost: 0.1 } }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
