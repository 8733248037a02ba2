# bad: the robot's sphere at the start touches a box
name: start-in-obstacle
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
obstacles:
  - box: { center: [0.35, 0, 1], size: [0.2, 1, 1] }
