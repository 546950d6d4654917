# Scenes that need a global planner (issue 27): the U-trap, the office and the corridor with
# their goals behind walls (scenarios/navigation/), and random fields crossed by two walls with
# a gap at one end each. Run it with and without the navigation layer,
#   dbugsim benchmark scenarios/suites/navigation.yaml --seeds 3 --out DIR \
#       --set planner.navigation.global_planner=astar
# and with =none or =theta_star (docs/benchmark.md, Crossing a map).
suite: navigation
scenes:
  - ../navigation
  - generate: random_field
    count: 5
    seed: 1
    parameters: {detour_walls: 2}
