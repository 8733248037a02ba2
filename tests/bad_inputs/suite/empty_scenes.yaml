# bad: an empty scene list
name: empty-scenes
scenes: []
avoiders: [straight]
