# bad: dropout 1 would blind the sensor; it must be < 1
name: sensor-dropout
sensor: { resolution_deg: 12, range: 4, dropout: 1 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
