# bad: the name names a folder: no '/'
name: a/b
scenes: [../ok_scene.yaml]
avoiders: [straight]
