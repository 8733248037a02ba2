# bad: two sensor variants with one name
name: variant-twice
scenes: [../ok_scene.yaml]
avoiders: [straight]
sensor_variants:
  - { name: clean }
  - { name: clean, dropout: 0.1 }
