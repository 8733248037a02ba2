# bad: a map where a parameter value belongs
name: avoider-map
scenes: [../ok_scene.yaml]
avoiders:
  - { id: pf, type: potential_field, parameters: { repulsive_gain: { a: 1 } } }
