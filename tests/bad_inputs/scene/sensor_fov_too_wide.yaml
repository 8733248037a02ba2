# bad: an azimuth field of view beyond 360 deg
name: sensor-fov
sensor: { resolution_deg: 12, range: 4, azimuth_fov_deg: 400 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
