# bad: a claim over a family no scene of the suite has
name: claim-family
scenes: [../ok_scene.yaml]
avoiders: [straight]
claims:
  - name: reaches
    statement: It reaches the goal.
    families: [forest]
    figures: [{statistic: rate, outcome: success}]
