# bad: seeds belong to generators
name: seed-file
scenes:
  - { file: ../ok_scene.yaml, seeds: [0, 3] }
avoiders: [straight]
