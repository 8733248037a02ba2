# bad: a generator that does not exist
name: unknown-generator
scenes:
  - { generator: jungle, seeds: [0, 3] }
avoiders: [straight]
