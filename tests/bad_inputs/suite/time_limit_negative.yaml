# bad: a negative time limit
name: time-limit
scenes: [../ok_scene.yaml]
avoiders: [straight]
time_limit: -5
