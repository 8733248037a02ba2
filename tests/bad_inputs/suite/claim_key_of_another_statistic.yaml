# bad: a threshold on a median (only share_above takes one)
name: claim-key
scenes: [../ok_scene.yaml]
avoiders: [straight]
claims:
  - name: calm
    statement: It does not swing.
    families: [file:ok_scene]
    figures: [{statistic: median, metric: oscillation, threshold: 2}]
