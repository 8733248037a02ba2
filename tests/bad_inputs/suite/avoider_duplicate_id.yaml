# bad: two entries with the same id
name: duplicate-id
scenes: [../ok_scene.yaml]
avoiders:
  - { id: pf, type: potential_field }
  - { id: pf, type: potential_field, parameters: { repulsive_gain: 0.01 } }
