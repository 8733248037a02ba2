# bad: claims given as a map, not a list
name: claims-map
scenes: [../ok_scene.yaml]
avoiders: [straight]
claims: {name: calm}
