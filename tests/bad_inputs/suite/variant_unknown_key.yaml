# bad: a sensor variant key that does not exist
name: variant-key
scenes: [../ok_scene.yaml]
avoiders: [straight]
sensor_variants:
  - { name: fast, fov: 90 }
