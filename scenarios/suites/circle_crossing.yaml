# The throughput benchmark: 500 of CrowdNav's circle-crossing scenes (seed 1), as
# `dbugsim generate circle_crossing --count 500 --seed 1` writes them.
suite: circle_crossing
scenes:
  - generate: circle_crossing
    count: 500
    seed: 1
