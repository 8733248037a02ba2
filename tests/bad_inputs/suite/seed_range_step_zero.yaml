# bad: a seed range with step 0
name: seeds-step
scenes:
  - { generator: forest, seeds: [0, 9, 0] }
avoiders: [straight]
