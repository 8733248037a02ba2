# bad: a horizontal ring (elevation field of view 0) on a grid without a 0 deg row
name: sensor-no-ring
sensor: { resolution_deg: 7, range: 4, elevation_fov_deg: 0 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
