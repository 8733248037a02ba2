# bad: traces takes true or false
name: traces
scenes: [../ok_scene.yaml]
avoiders: [straight]
traces: sometimes
