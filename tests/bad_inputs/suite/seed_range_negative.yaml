# bad: a negative seed
name: seeds-negative
scenes:
  - { generator: forest, seeds: [-1, 3] }
avoiders: [straight]
