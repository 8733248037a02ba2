# bad: an unclosed flow map
name: syntax
start: { position: [0, 0, 1]
goal: { position: [2, 0, 1] }
