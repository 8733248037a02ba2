name: thesis
seed: 0
repetitions: 1
traces: true
scenes:
  - file: scenes/thesis/sim1_narrow_passage.yaml
    published: {time_s: 20, mean_speed_mps: 0.159, source: "thesis sim. 1, fig. 4.1"}
  - scenes/examples/free.yaml
avoiders:
  - orm
  - straight
