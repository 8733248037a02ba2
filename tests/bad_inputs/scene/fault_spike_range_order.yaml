# bad: spike_range with min > max
name: fault-spike-order
sensor: { resolution_deg: 12, range: 4, faults: { spike: 0.1, spike_range: [1, 0.5] } }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
