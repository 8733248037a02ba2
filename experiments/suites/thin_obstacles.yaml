# The price of the motion law's noisy d_obs (algorithms/obstacle_distance.h): beside obstacles a
# few centimetres thin, which fill too little of a 3 x 3-ray cell, the least cell median can read
# far more clearance than there is, so the slow-down is weaker under noise than on the clean
# sensor. Forests of trunks 3-8 cm in radius and pillar mazes of 3 cm pillars and walls, clean and
# noisy 3 deg sensor: 15 scenes x 2 variants x 3 avoiders = 90 episodes, with traces, whose
# `clearance_m` (true) and `sensed_clearance_m` (the law's d_obs - R) columns show the difference.
# `oabench run experiments/suites/thin_obstacles.yaml --jobs 2` takes about 40 s.
name: thin_obstacles
seed: 11
repetitions: 1
time_limit_factor: 4
time_limit_min: 30
traces: true
scenes:
  - {generator: forest, seeds: [200, 209], parameters: {length: 7, width: 5, height: 3, density: 0.8, min_radius: 0.03, max_radius: 0.08}}
  - {generator: pillar_maze, seeds: [200, 204], parameters: {rows: 3, columns: 3, cell: 1.8, pillar_radius: 0.03, wall: 0.03}}
avoiders: [orm, vfh3d, mrpt_nd]
sensor_variants:
  - {name: clean, resolution_deg: 3}
  - {name: noisy, resolution_deg: 3, noise_stddev: 0.03, dropout: 0.05}
