# bad: a sensor variant's motion law that does not exist
name: variant-law
scenes: [../ok_scene.yaml]
avoiders: [straight]
sensor_variants:
  - {name: turning, motion_law: diff}
