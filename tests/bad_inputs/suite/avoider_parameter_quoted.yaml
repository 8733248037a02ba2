# bad: a quoted number (a string, as in scene files)
name: quoted-parameter
scenes: [../ok_scene.yaml]
avoiders:
  - { id: pf, type: potential_field, parameters: { repulsive_gain: "0.01" } }
