# bad: a shape the format does not have
name: unknown-shape
sensor: { resolution_deg: 12, range: 4 }
start: { position: [0, 0, 1] }
goal: { position: [2, 0, 1] }
bounds: { min: [-1, -2, 0], max: [3, 2, 2] }
obstacles:
  - cone: { center: [1, 1, 1], radius: 0.2 }
