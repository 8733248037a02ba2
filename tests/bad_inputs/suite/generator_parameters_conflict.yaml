# bad: each value is in range, but min_radius > max_radius (checked when the scene is built)
name: generator-conflict
scenes:
  - { generator: forest, parameters: { min_radius: 0.5, max_radius: 0.2 } }
avoiders: [straight]
