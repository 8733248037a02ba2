# bad: an id with a space (ids go into file names and keys)
name: bad-id
scenes: [../ok_scene.yaml]
avoiders:
  - { id: my pf, type: potential_field }
