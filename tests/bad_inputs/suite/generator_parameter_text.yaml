# bad: a generator parameter that is not a number
name: generator-text
scenes:
  - { generator: forest, parameters: { density: thick } }
avoiders: [straight]
