# Rebuilds Vikenmark 2006, section 4.2, simulation 1 ("Motion in narrow spaces", figure 4.1):
# the robot enters a narrow passage and travels along it; "the narrow passage had a radius of
# 0.5 m", so obstacles all around the robot are about 0.2 m from its surface. The thesis took
# 20 s at a mean 0.159 m/s, so its path was about 3.2 m (time x mean speed).
# Guessed: the passage is a straight tube (meshes/tube_r0.5_l1.obj, 32-sided, inner radius
# 0.5 m, 1 m long) along the start-goal line from x = 1 to x = 2; it pierces a wall at x = 1
# that fills the cross-section, around a 1 m square hole the tube's mouth is inscribed in (the
# corner gaps, 0.2 m, are too small for the robot), so the tube is the only way. Two boxes and
# a sphere before the wall make the approach cluttered. Floor, ceiling, side and end walls.
# Start and goal make a 3.1 m path. Tried: a 2 m tube with a 4.2 m path (the ORM took 34.5 s at
# 0.123 m/s) and a 1.5 m tube with a 3.2 m path (26 s, 0.112 m/s): inside a tube with 0.2 m of
# clearance the motion law's slow-down caps the speed at 0.1 m/s, so 20 s at a mean 0.159 m/s
# leave room for about a metre of tube.
name: sim1_narrow_passage
robot: { radius: 0.3, max_speed: 0.3, max_turn_rate: 0.7 }
control: { period: 0.25, security_distance: 0.6 }
sensor: { resolution_deg: 3 }
start: { position: [-0.8, 0, 1.5], heading: [1, 0, 0] }
goal: { position: [2.6, 0, 1.5], tolerance: 0.3 }
bounds: { min: [-1.5, -2.5, 0], max: [5, 2.5, 3] }
time_limit: 90
obstacles:
  - mesh: { file: meshes/tube_r0.5_l1.obj, position: [1, 0, 1.5] }
  # The wall at x = 1 (its back face at the tube's mouth) with a hole y, z in centre +- 0.5.
  - box: { center: [0.9, -1.5, 1.5], size: [0.2, 2, 3] }   # y in [-2.5, -0.5]
  - box: { center: [0.9, 1.5, 1.5], size: [0.2, 2, 3] }    # y in [0.5, 2.5]
  - box: { center: [0.9, 0, 0.5], size: [0.2, 1, 1] }      # below, z in [0, 1]
  - box: { center: [0.9, 0, 2.5], size: [0.2, 1, 1] }      # above, z in [2, 3]
  # Clutter on the approach.
  - box: { center: [0.2, 1.2, 0.6], size: [0.6, 0.6, 1.2] }
  - box: { center: [0.3, -1.1, 2.3], size: [0.5, 0.8, 0.6] }
  - sphere: { center: [0.1, 0.9, 2.2], radius: 0.3 }
  - box: { center: [1.75, 0, -0.05], size: [6.7, 5.2, 0.1] } # floor
  - box: { center: [1.75, 0, 3.05], size: [6.7, 5.2, 0.1] }  # ceiling
  - box: { center: [1.75, -2.55, 1.5], size: [6.7, 0.1, 3.2] }
  - box: { center: [1.75, 2.55, 1.5], size: [6.7, 0.1, 3.2] }
  - box: { center: [-1.55, 0, 1.5], size: [0.1, 5.2, 3.2] }
  - box: { center: [5.05, 0, 1.5], size: [0.1, 5.2, 3.2] }
