# bad: a 2 deg azimuth field of view between two rays of the 7 deg grid
name: sensor-no-ray
sensor: { resolution_deg: 7, range: 4, azimuth_fov_deg: 2 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
