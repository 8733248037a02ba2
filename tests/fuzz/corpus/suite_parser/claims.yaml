name: claims
seed: 2026
time_limit_factor: 4
scenes:
  - {generator: u_trap, seeds: [0, 3], parameters: {width: 2.5, depth: 1.5, base_distance: 3, cup: 1}}
  - {generator: room, seeds: [0, 2], parameters: {length: 6, width: 4, boxes: 12}}
avoiders: [orm, straight]
sensor_variants:
  - {name: clean, resolution_deg: 3}
  - {name: clean_heading, resolution_deg: 3, motion_law: heading, d_obs: centre}
claims:
  - name: no_trap
    statement: "It is not trapped: it reaches the goal."
    source: thesis chapter 5
    note: Why.
    families: [u_trap, room]
    figures:
      - {statistic: rate, outcome: success}
      - {statistic: quantile, q: 0.9, metric: oscillation, over: successes, label: p90}
      - {statistic: share_above, metric: goal_deviation_max_deg, threshold: 90}
      - {statistic: mean, metric: toward_obstacle_fraction}
      - {statistic: median, metric: oscillation}
