# bad: d_obs is measured from the surface or the centre, nothing else
name: d-obs
control: { d_obs: center }
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
