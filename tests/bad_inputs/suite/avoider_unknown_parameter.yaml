# bad: a parameter the avoider does not have
name: avoider-key
scenes: [../ok_scene.yaml]
avoiders:
  - { id: pf, type: potential_field, parameters: { speed: 2 } }
