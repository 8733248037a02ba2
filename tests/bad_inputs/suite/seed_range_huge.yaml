# bad: a seed range of 1e8 scenes (they would fill the memory before anything ran)
name: huge-seeds
scenes:
  - {generator: forest, seeds: [0, 100000000]}
avoiders: [straight]
