# bad: a sensor variant without a name
name: variant-name
scenes: [../ok_scene.yaml]
avoiders: [straight]
sensor_variants:
  - { noise_stddev: 0.02 }
