# The corridor of scenarios/maps/corridor.yaml with its goal in the middle room below it
# ([10, 15] x [0, 1.7] m), whose door is at x = 12.2 to 12.9 m: the straight line from the
# corridor's start meets the wall between the rooms and the corridor near x = 5.7 m. Two of the
# people of scenarios/corridor.yaml walk toward the robot; the global planner is on.
name: corridor_side_room
dt: 0.03
duration: 60.0

robot:
  start: {x: 1.0, y: 2.5, theta: 0.0}
  axle_length: 0.15
  wheel_radius: 0.024
  radius: 0.075
  limits: {v_max: 0.8, omega_max: 3.0, accel_max: 1.5, alpha_max: 10.0}

goal: {x: 11.0, y: 0.8, tolerance: 0.1}

map: {file: ../maps/corridor.yaml}

obstacles:
  - {shape: circle, radius: 0.25, motion: {x: "18.5 - 0.5*t", y: "2.9"}}
  - {shape: circle, radius: 0.25, motion: {x: "16.0 - 0.35*t", y: "2.15"}}

planner:
  d_min: 0.3
  obstacle_distance: centre
  bug0: {g1: 0.5, g2: 5.0}
  navigation: {global_planner: astar}
