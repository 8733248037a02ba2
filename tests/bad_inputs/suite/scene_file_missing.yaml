# bad: a scene file that is not there
name: scene-missing
scenes: [nowhere.yaml]
avoiders: [straight]
