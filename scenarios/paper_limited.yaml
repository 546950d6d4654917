# The paper's test scenario (method §4) with a robot that has limits, as a real one does: the
# paper's robot accelerates without bound and, 4 m from the goal, starts at 2 m/s with wheels at
# 83 rad/s. Here it is held to 0.5 m/s, 3 rad/s, 1 m/s^2 and wheels at 25 rad/s (0.6 m/s).
name: paper_limited
dt: 0.03
duration: 15.0

robot:
  start: {x: 0.0, y: 0.0, theta: 0.0}
  axle_length: 0.15    # L
  wheel_radius: 0.024  # r
  radius: 0.075        # footprint: the robot is a disc of diameter L
  limits: {v_max: 0.5, omega_max: 3.0, accel_max: 1.0, wheel_speed_max: 25.0}

goal: {x: 4.0, y: 0.0, tolerance: 0.01}

obstacles:
  - {shape: circle, radius: 0.075, motion: {x: "1.0", y: "0.1*sin(t/2)"}}
  - {shape: circle, radius: 0.075, motion: {x: "2.0 + 0.2*cos(t/2)", y: "-0.2 + 0.2*sin(t/2)"}}
  - {shape: circle, radius: 0.075, motion: {x: "3.0", y: "0.1*cos(t/2)"}}
  - {shape: circle, radius: 0.075, motion: {x: "1.0 + 0.5*cos(t/2)", y: "0.25"}}
  - {shape: circle, radius: 0.075, motion: {x: "3.0 + 0.5*sin(t/2)", y: "-0.25"}}
  - {shape: circle, radius: 0.075, motion: {x: "2.0 + 2.0*sin(2*t)", y: "0.5"}}
  - {shape: circle, radius: 0.075, motion: {x: "2.0 + 2.0*cos(2*t)", y: "-0.5"}}

planner:
  d_min: 0.2                  # method §2
  obstacle_distance: centre   # d_obs centre to centre (method §2, our reading)
  bug0: {g1: 0.5, g2: 5.0}    # middle of the D-Bug0 box (method §2, our reading)
  dbug0:                      # method §3
    population: 20            # NP
    generations: 100          # G_max
    F: 0.5
    CR: 0.5
    horizon: 10               # h, ticks
    bounds: {s: [-1.0, 1.0], g1: [0.0, 1.0], g2: [0.0, 10.0]}
    repair: resample          # mutants outside the box: resample (default) or clip
    prediction: oracle        # oracle (default) or constant_velocity
    seed: 1                   # default seed; `--seed` overrides
