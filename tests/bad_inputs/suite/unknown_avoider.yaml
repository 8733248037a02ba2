# bad: an avoider type that is not registered
name: unknown-avoider
scenes: [../ok_scene.yaml]
avoiders: [warp]
