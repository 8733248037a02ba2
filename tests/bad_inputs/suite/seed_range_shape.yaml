# bad: four numbers are not a range
name: seeds-shape
scenes:
  - { generator: forest, seeds: [0, 1, 2, 3] }
avoiders: [straight]
