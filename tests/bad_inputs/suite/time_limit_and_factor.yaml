# bad: time_limit and time_limit_factor together
name: time-limit-both
scenes: [../ok_scene.yaml]
avoiders: [straight]
time_limit: 30
time_limit_factor: 4
