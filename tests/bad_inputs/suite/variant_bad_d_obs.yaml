# bad: a sensor variant's d_obs that is neither surface nor centre
name: variant-d-obs
scenes: [../ok_scene.yaml]
avoiders: [straight]
sensor_variants:
  - {name: near, d_obs: center}
