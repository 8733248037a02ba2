# bad: no goal
name: missing-goal
start: { position: [0, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
