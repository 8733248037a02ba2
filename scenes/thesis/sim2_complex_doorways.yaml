# Rebuilds Vikenmark 2006, section 4.2, simulation 2 ("Motion in complex scenario", figure 4.2):
# when passing the doorways the robot moved among close obstacles, and for almost all of the
# run it had to direct its motion toward obstacles. The thesis took 30 s at a mean 0.153 m/s,
# so its path was about 4.6 m (time x mean speed).
# Guessed: two walls across a closed corridor, each with one doorway 1 x 1 m (0.2 m to spare each
# side of the robot, as in simulation 1's passage) off the start-goal line and off each other: the
# first at x = 1.2 up and to the left, the second at x = 2.8 down and to the right; the goal 4 m
# from the start, so that the way through both doorways is about 4.3 m. Floor, ceiling, side and
# end walls close the corridor.
# Tried (the ORM, surface d_obs): 0.9 x 0.9 m doorways 0.3 and 0.4 m off the line, walls at
# x = 1.5 and 3.5, goal 5 m away and a box hanging from the ceiling between the walls (a 6.2 m
# way): a 120 s timeout before the second doorway; the same with 1 m doorways: 52 s at 0.125
# m/s; 1 m doorways on this 4 m corridor 0.4 m and 0.5 m off the line: 38 s and 43 s. The
# thesis gives no dimensions; its time and speed fix the way's length, not the doorways.
name: sim2_complex_doorways
robot: { radius: 0.3, max_speed: 0.3, max_turn_rate: 0.7 }
control: { period: 0.25, security_distance: 0.6 }
sensor: { resolution_deg: 3 }
start: { position: [0, 0, 1.5], heading: [1, 0, 0] }
goal: { position: [4, 0, 1.5], tolerance: 0.3 }
bounds: { min: [-1, -2.5, 0], max: [5, 2.5, 3] }
time_limit: 120
obstacles:
  # Wall 1, x = 1.2; doorway y in [-0.2, 0.8], z in [1.2, 2.2].
  - box: { center: [1.2, -1.35, 1.5], size: [0.2, 2.3, 3] }  # y in [-2.5, -0.2]
  - box: { center: [1.2, 1.65, 1.5], size: [0.2, 1.7, 3] }   # y in [0.8, 2.5]
  - box: { center: [1.2, 0.3, 0.6], size: [0.2, 1, 1.2] }    # below
  - box: { center: [1.2, 0.3, 2.6], size: [0.2, 1, 0.8] }    # above
  # Wall 2, x = 2.8; doorway y in [-0.8, 0.2], z in [0.8, 1.8].
  - box: { center: [2.8, -1.65, 1.5], size: [0.2, 1.7, 3] }  # y in [-2.5, -0.8]
  - box: { center: [2.8, 1.35, 1.5], size: [0.2, 2.3, 3] }   # y in [0.2, 2.5]
  - box: { center: [2.8, -0.3, 0.4], size: [0.2, 1, 0.8] }   # below
  - box: { center: [2.8, -0.3, 2.4], size: [0.2, 1, 1.2] }   # above
  - box: { center: [1.5, 0, -0.05], size: [6.2, 5.2, 0.1] }  # floor
  - box: { center: [1.5, 0, 3.05], size: [6.2, 5.2, 0.1] }   # ceiling
  - box: { center: [1.5, -2.55, 1.5], size: [6.2, 0.1, 3.2] }
  - box: { center: [1.5, 2.55, 1.5], size: [6.2, 0.1, 3.2] }
  - box: { center: [-1.05, 0, 1.5], size: [0.1, 5.2, 3.2] }
  - box: { center: [5.05, 0, 1.5], size: [0.1, 5.2, 3.2] }
