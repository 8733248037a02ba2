name: dup
time_limit: 10
time_limit_factor: 2
scenes:
  - {generator: room, seeds: [0, 2, 1], parameters: {boxes: 3}}
  - {generator: room, seed: 1, parameters: {boxes: 3}}
avoiders: [straight]
sensor_variants: [{name: a}, {name: a}]
