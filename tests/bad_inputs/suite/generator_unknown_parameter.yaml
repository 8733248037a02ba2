# bad: a parameter the forest does not have
name: generator-key
scenes:
  - { generator: forest, parameters: { trees: 40 } }
avoiders: [straight]
