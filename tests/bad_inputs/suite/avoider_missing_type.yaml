# bad: an avoider entry without its type
name: missing-type
scenes: [../ok_scene.yaml]
avoiders:
  - { id: pf }
