# bad: one entry with a file and a generator
name: two-sources
scenes:
  - { file: ../ok_scene.yaml, generator: forest }
avoiders: [straight]
