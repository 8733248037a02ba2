# bad: a sensor grid step of 0 deg
name: sensor-resolution
sensor: { resolution_deg: 0, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
