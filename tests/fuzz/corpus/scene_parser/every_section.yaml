name: sections
robot: { radius: 0.3, max_speed: 0.3, max_turn_rate: 0.7 }
control: { period: 0.25, security_distance: 0.6, motion_law: holonomic, slow_down: true }
sensor:
  resolution_deg: 3
  range: 8
  azimuth_fov_deg: 360
  elevation_fov_deg: 180
  noise_stddev: 0.01
  dropout: 0.05
  faults: { nan: 0.01, inf: 0.01, spike: 0.02, spike_range: [0.1, 0.5], empty_scan: 0.1 }
start: { position: [0, 0, 1], heading: [1, 0, 0] }
goal: { position: [5, 0, 1], tolerance: 0.3 }
bounds: { min: [-1, -2.5, 0], max: [6, 2.5, 2] }
time_limit: 150
obstacles:
  - sphere: { center: [1.5, 0, 1], radius: 0.45 }
  - cylinder: { center: [4.3, 0, 1.8], radius: 0.15, height: 1.6, rpy_deg: [90, 0, 0] }
  - box: { center: [3.5, 1.5, 1], size: [0.4, 0.4, 2], rpy_deg: [0, 0, 30] }
  - points: [[2, 2, 1], [2, 2.1, 1], [2, 2, 1]]
