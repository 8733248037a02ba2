name: bad suite
seeds: 1
scenes:
  - {file: scenes/examples/missing.yaml}
  - {generator: nowhere, seeds: [5, 2]}
  - {barn: 300}
avoiders:
  - {type: orm, parameters: {sector_size_deg: 0.1}}
  - orm
  - orm
