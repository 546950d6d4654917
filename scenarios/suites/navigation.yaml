# Scenes that need a global planner (issue 27): run with and without the navigation layer,
#   dbugsim benchmark scenarios/suites/navigation.yaml --seeds 3 --out DIR \
#       --set planner.navigation.global_planner=astar
# and with =none (docs/benchmark.md, Crossing a map).
suite: navigation
scenes:
  - ../navigation
