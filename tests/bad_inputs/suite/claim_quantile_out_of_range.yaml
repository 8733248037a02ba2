# bad: a quantile beyond 1
name: claim-quantile
scenes: [../ok_scene.yaml]
avoiders: [straight]
claims:
  - name: calm
    statement: It does not swing.
    families: [file:ok_scene]
    figures: [{statistic: quantile, q: 90, metric: oscillation}]
