# bad: a goal without its position
name: missing-goal-position
start: { position: [0, 0, 1] }
goal: { tolerance: 0.2 }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
