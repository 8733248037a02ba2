# bad: a speed beyond any robot (the path length overflowed)
name: speed-huge
robot: { max_speed: 1e300 }
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
