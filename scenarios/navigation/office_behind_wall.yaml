# The office of scenarios/maps/office.yaml with its goal behind the wall at x = 4 m that closes
# off the desks' corner from y = 5.2 m up: the straight line from the sofa side runs into it, the
# way goes down round its end. The colleague between the desks and the rolling chair of
# scenarios/office.yaml walk on; the global planner is on.
name: office_behind_wall
dt: 0.03
duration: 60.0

robot:
  start: {x: 6.0, y: 7.5, theta: 3.14159}
  axle_length: 0.15
  wheel_radius: 0.024
  radius: 0.075
  limits: {v_max: 0.8, omega_max: 3.0, accel_max: 1.5, alpha_max: 10.0}

goal: {x: 3.0, y: 7.5, tolerance: 0.1}

map: {file: ../maps/office.yaml}

obstacles:
  - {shape: circle, radius: 0.25, motion: {x: "3.05 + 2.0*sin(0.3*t)", y: "2.35"}}
  - {shape: box, width: 0.5, height: 0.5, motion: {x: "5.0 + 0.6*sin(0.5*t)", y: "0.8", theta: "0.4*t"}}

planner:
  d_min: 0.3
  obstacle_distance: centre
  bug0: {g1: 0.5, g2: 5.0}
  navigation: {global_planner: astar}
