# Rebuilds Vikenmark 2006, section 4.2, simulation 4 ("Motion in a cluttered scenario",
# figure 4.4): "A ceiling and a floor were added to force the robot to navigate in between the
# obstacles"; the robot had to move toward obstacles and far from the goal direction. The
# thesis took 33 s at a mean 0.162 m/s (about 5.3 m of path).
# Guessed: floor at z = 0 and ceiling at z = 2, side walls at y = +-2.5 (the thesis names only
# floor and ceiling; the walls keep the robot from going around the clutter), and a dozen
# spheres, boxes and cylinders placed by hand between start and goal, the straight line
# blocked, gaps of 0.7-1.2 m between them.
# Tried (the ORM, surface d_obs): this scene, 97 s at 0.077 m/s (the ORM goes between the
# obstacles, as the thesis describes, but passes them 3 to 10 cm off, where the motion law's
# slow-down caps its speed); every obstacle 15% and 30% smaller: 78 s and 67 s; only the floor
# and ceiling, as the thesis names them: 116 s; d_obs from the centre: a timeout. The thesis
# took 33 s at 0.162 m/s (a 5.3 m path), so its clutter left wider ways than this guess.
name: sim4_cluttered_floor_ceiling
robot: { radius: 0.3, max_speed: 0.3, max_turn_rate: 0.7 }
control: { period: 0.25, security_distance: 0.6 }
sensor: { resolution_deg: 3 }
start: { position: [0, 0, 1], heading: [1, 0, 0] }
goal: { position: [5, 0, 1], tolerance: 0.3 }
bounds: { min: [-1, -2.5, 0], max: [6, 2.5, 2] }
time_limit: 150
obstacles:
  - sphere: { center: [1.5, 0, 1], radius: 0.45 }
  - cylinder: { center: [1.3, 1.3, 1], radius: 0.25, height: 2 }
  - cylinder: { center: [1.4, -1.4, 1], radius: 0.2, height: 2 }
  - box: { center: [2.4, 0.7, 0.4], size: [0.6, 0.8, 0.8] }
  - box: { center: [2.5, -0.6, 1.6], size: [0.7, 0.7, 0.8] }
  - sphere: { center: [2.6, 1.8, 1.4], radius: 0.35 }
  - cylinder: { center: [3.3, 0, 1], radius: 0.3, height: 2 }
  - sphere: { center: [3.4, -1.5, 0.6], radius: 0.4 }
  - box: { center: [3.5, 1.5, 1], size: [0.4, 0.4, 2], rpy_deg: [0, 0, 30] }
  - sphere: { center: [4.2, 0.8, 1.5], radius: 0.3 }
  - box: { center: [4.2, -0.7, 0.5], size: [0.5, 0.5, 1] }
  - cylinder: { center: [4.3, 0, 1.8], radius: 0.15, height: 1.6, rpy_deg: [90, 0, 0] }
  - box: { center: [2.5, 0, -0.05], size: [7.2, 5.2, 0.1] } # floor
  - box: { center: [2.5, 0, 2.05], size: [7.2, 5.2, 0.1] }  # ceiling
  - box: { center: [2.5, -2.55, 1], size: [7.2, 0.1, 2.2] }
  - box: { center: [2.5, 2.55, 1], size: [7.2, 0.1, 2.2] }
  - box: { center: [-1.05, 0, 1], size: [0.1, 5.2, 2.2] }
  - box: { center: [6.05, 0, 1], size: [0.1, 5.2, 2.2] }
