# bad: a motion law that does not exist
name: motion-law
control: { motion_law: diff }
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
