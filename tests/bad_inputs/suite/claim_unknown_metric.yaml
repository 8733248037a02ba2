# bad: a claim figure over a column that is no metric of episodes.csv
name: claim-metric
scenes: [../ok_scene.yaml]
avoiders: [straight]
claims:
  - name: calm
    statement: It does not swing.
    families: [file:ok_scene]
    figures: [{statistic: median, metric: outcome}]
