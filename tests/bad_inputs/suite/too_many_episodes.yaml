# bad: more episodes than any machine runs (11 scenes x 1e6 repetitions)
name: too-many
repetitions: 1000000
scenes:
  - {generator: forest, seeds: [0, 10]}
avoiders: [straight]
