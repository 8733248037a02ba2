# bad: a sensor key the format does not have
name: sensor-key
sensor: { resolution_deg: 12, range: 4, beams: 16 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
