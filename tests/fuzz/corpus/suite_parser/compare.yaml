name: compare
seed: 2026
repetitions: 2
time_limit_factor: 4
time_limit_min: 30
traces: false
motion_law: heading
output: results/fuzz
scenes:
  - {generator: forest, seeds: [0, 12], parameters: {length: 7, width: 5, height: 3}}
  - {generator: bent_tube, seed: 3, parameters: {bends: 1, straight: 1.5}, time_limit_factor: 10}
  - {barn: [0, 297, 27]}
  - {file: scenes/examples/wall.yaml, time_limit: 60}
avoiders:
  - orm
  - {id: orm_wide, type: orm, parameters: {security_distance: 1, sector_size_deg: 6}}
  - vfh3d
  - potential_field
  - mrpt_nd
sensor_variants:
  - {name: clean, resolution_deg: 6}
  - {name: noisy, resolution_deg: 6, noise_stddev: 0.03, dropout: 0.05, range: 5}
