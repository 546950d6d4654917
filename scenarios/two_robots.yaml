# Two of the paper's robots swap ends of the paper's 4 m course, each through the obstacles
# of Table I and past the other. Each senses the other as a moving obstacle; neither knows
# where the other will go, so planners extrapolate what they observe (constant_velocity, the
# default where something moves by no script). Robot 1 is driven by the planner the run is
# given, robot 2 by D-Bug0 with seed + 1. d_min is 0.3 m, not the paper's 0.2: two robots
# close at twice a robot's speed, and at 0.2 m (centre to centre, 5 cm between them) D-Bug0's
# robots begin to avoid each other too late and graze.
name: two_robots
dt: 0.03
duration: 15.0

robots:
  - start: {x: 0.0, y: 0.0, theta: 0.0}
    goal: {x: 4.0, y: 0.0, tolerance: 0.01}
  - start: {x: 4.0, y: 0.05, theta: 3.141592653589793}
    goal: {x: 0.0, y: 0.05, tolerance: 0.01}
    planner: dbug0

obstacles:
  - {shape: circle, radius: 0.075, motion: {x: "1.0", y: "0.1*sin(t/2)"}}
  - {shape: circle, radius: 0.075, motion: {x: "2.0 + 0.2*cos(t/2)", y: "-0.2 + 0.2*sin(t/2)"}}
  - {shape: circle, radius: 0.075, motion: {x: "3.0", y: "0.1*cos(t/2)"}}
  - {shape: circle, radius: 0.075, motion: {x: "1.0 + 0.5*cos(t/2)", y: "0.25"}}
  - {shape: circle, radius: 0.075, motion: {x: "3.0 + 0.5*sin(t/2)", y: "-0.25"}}

planner:
  d_min: 0.3
