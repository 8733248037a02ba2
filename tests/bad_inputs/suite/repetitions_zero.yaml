# bad: zero repetitions
name: repetitions
scenes: [../ok_scene.yaml]
avoiders: [straight]
repetitions: 0
