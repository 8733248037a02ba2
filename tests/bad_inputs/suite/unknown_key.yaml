# bad: a key suites do not have
name: unknown
scenes: [../ok_scene.yaml]
avoiders: [straight]
workers: 4
