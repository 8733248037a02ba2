# bad: a dropout of 1 in a sensor variant
name: variant-dropout
scenes: [../ok_scene.yaml]
avoiders: [straight]
sensor_variants:
  - { name: blind, dropout: 1 }
