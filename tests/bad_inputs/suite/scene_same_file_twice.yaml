# bad: one scene file under two spellings (it would run, and count, twice)
name: same-file
scenes: [../ok_scene.yaml, ./../ok_scene.yaml]
avoiders: [straight]
