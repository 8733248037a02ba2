# bad: a claim figure with a statistic that does not exist
name: claim-statistic
scenes: [../ok_scene.yaml]
avoiders: [straight]
claims:
  - name: calm
    statement: It does not swing.
    families: [file:ok_scene]
    figures: [{statistic: mode, metric: oscillation}]
