# bad: a forest density beyond its range
name: generator-range
scenes:
  - { generator: forest, seed: 1, parameters: { density: 9 } }
avoiders: [straight]
