# bad: an unclosed sequence
name: syntax
scenes: [../ok_scene.yaml
avoiders: [straight]
