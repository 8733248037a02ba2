# bad: seed and seeds together
name: seed-and-seeds
scenes:
  - { generator: forest, seed: 1, seeds: [0, 3] }
avoiders: [straight]
