# bad: the same scene twice
name: repeated
scenes: [../ok_scene.yaml, ../ok_scene.yaml]
avoiders: [straight]
