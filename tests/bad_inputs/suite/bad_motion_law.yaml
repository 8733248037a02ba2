# bad: a motion law that does not exist
name: motion-law
scenes: [../ok_scene.yaml]
avoiders: [straight]
motion_law: diff
