# bad: a name of dots only (results/.. would be the current folder)
name: ..
scenes: [../ok_scene.yaml]
avoiders: [straight]
