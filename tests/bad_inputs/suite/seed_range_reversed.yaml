# bad: a seed range whose last is below its first
name: seeds-reversed
scenes:
  - { generator: forest, seeds: [5, 2] }
avoiders: [straight]
