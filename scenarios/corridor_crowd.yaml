# A robot goes down a 12 m corridor, 3 m wide, against and with the flow of eight pedestrians
# who walk its length and back. Five steer by ORCA and three by the social force model; all of
# them see the robot and make room for it, as people do. Planners see them as moving obstacles
# and extrapolate their observed velocities (the default where agents react).
name: corridor_crowd
dt: 0.05
duration: 25.0

robot:
  start: {x: 0.5, y: 0.0, theta: 0.0}
  radius: 0.2
  limits: {v_max: 0.8, omega_max: 3.0, accel_max: 1.5, alpha_max: 10.0}

goal: {x: 11.5, y: 0.0, tolerance: 0.1}

episode: {on_collision: continue}

obstacles:
  - {shape: wall, from: [-0.5, 1.6], to: [12.5, 1.6], thickness: 0.2}
  - {shape: wall, from: [-0.5, -1.6], to: [12.5, -1.6], thickness: 0.2}

agents:
  # Toward the robot, then back.
  - {start: [11.0, 0.6], goal: [1.0, 0.6], loop: true, radius: 0.25, preferred_speed: 1.0}
  - {start: [9.0, -0.5], goal: [1.0, -0.5], loop: true, radius: 0.25, preferred_speed: 0.8}
  - {start: [7.0, 0.1], goal: [1.0, 0.1], loop: true, radius: 0.25, preferred_speed: 1.1,
     behaviour: social_force}
  - {start: [12.0, -1.0], goal: [0.5, -1.0], loop: true, radius: 0.25, preferred_speed: 0.9}
  # The same way as the robot, ahead of it, then back.
  - {start: [2.0, -0.8], goal: [11.5, -0.8], loop: true, radius: 0.25, preferred_speed: 0.7}
  - {start: [3.5, 0.9], goal: [11.5, 0.9], loop: true, radius: 0.25, preferred_speed: 0.9,
     behaviour: social_force}
  - {start: [5.0, 0.3], goal: [11.0, 0.3], loop: true, radius: 0.25, preferred_speed: 0.6}
  - {start: [6.0, -0.3], goal: [11.0, -0.3], loop: true, radius: 0.25, preferred_speed: 1.2,
     behaviour: social_force}

planner:
  d_min: 0.6
