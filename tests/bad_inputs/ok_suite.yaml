# A valid suite for the command-line cases (they are bad elsewhere).
name: ok
traces: false
scenes: [ok_scene.yaml]
avoiders: [straight]
