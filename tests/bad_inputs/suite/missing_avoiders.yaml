# bad: no avoiders
name: missing-avoiders
scenes: [../ok_scene.yaml]
