# bad: a parameter value out of its range
name: avoider-range
scenes: [../ok_scene.yaml]
avoiders:
  - { id: pf, type: potential_field, parameters: { repulsive_gain: -1 } }
