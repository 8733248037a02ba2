# bad: an empty value on the last line (reported at its key, not past the end)
name: empty-value
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
time_limit:
