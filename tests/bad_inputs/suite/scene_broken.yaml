# bad: a scene file that exists but is itself bad (its own place is named)
name: scene-broken
scenes: [../scene/negative_radius.yaml]
avoiders: [straight]
