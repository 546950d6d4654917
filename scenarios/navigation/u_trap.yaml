# A U-shaped wall between the robot and its goal, open toward the robot: the trap every planner
# that steers for the goal falls into (issue 27). The straight line to the goal runs into the
# U's bottom; the way round is 2 m up or down and back. The goal's tolerance is more than the
# robot's radius, within which CrowdNav's planners (SARL) stop short of a goal. Run it with
# --global-planner astar (docs/scenes.md).
name: u_trap
dt: 0.03
duration: 40.0

robot:
  start: {x: 0.0, y: 0.0, theta: 0.0}
  axle_length: 0.15
  wheel_radius: 0.024
  radius: 0.075

goal: {x: 6.0, y: 0.0, tolerance: 0.1}

obstacles:
  # The U: its bottom across the way at x = 3.5, its arms back toward the robot.
  - {shape: wall, from: [3.5, -1.5], to: [3.5, 1.5], thickness: 0.1}
  - {shape: wall, from: [1.5, 1.5], to: [3.5, 1.5], thickness: 0.1}
  - {shape: wall, from: [1.5, -1.5], to: [3.5, -1.5], thickness: 0.1}

planner:
  d_min: 0.2
  obstacle_distance: centre
  bug0: {g1: 0.5, g2: 5.0}
