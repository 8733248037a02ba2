# bad: spike_range as one number
name: fault-spike-shape
sensor: { resolution_deg: 12, range: 4, faults: { spike_range: 0.5 } }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
