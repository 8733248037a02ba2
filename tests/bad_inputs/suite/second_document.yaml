# bad: a second YAML document (it would be ignored)
name: first
scenes: [../ok_scene.yaml]
avoiders: [straight]
---
avoiders: [warp]
