# The standard suite: the paper's scenario, every shipped scene and 20 scenes of each generated
# family. `dbugsim benchmark scenarios/suites/standard.yaml --seeds 3 --out DIR` runs it.
suite: standard
scenes:
  - ..                  # every scenarios/*.yaml: the paper's scenario and the shipped scenes
  - generate: paper_perturbed
    count: 20
    seed: 1
  - generate: random_field
    count: 20
    seed: 1
  - generate: corridor
    count: 20
    seed: 1
  - generate: circle_crossing
    count: 20
    seed: 1
  - generate: square_crossing
    count: 20
    seed: 1
