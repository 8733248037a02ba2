# bad: a seed must be a whole number
name: seed-fraction
scenes:
  - { generator: forest, seed: 1.5 }
avoiders: [straight]
