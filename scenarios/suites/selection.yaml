# The scenes that chose dbug0-safe's extensions (tools/dbug0_selection.sh; docs/method.md,
# Extensions): the generated families drawn with seed 2 and CrowdNav's validation cases, so
# that none of them is a scene the variant is reported on (the standard suite draws seed 1,
# the crowdnav suite the test cases).
suite: selection
scenes:
  - generate: paper_perturbed
    count: 20
    seed: 2
  - generate: random_field
    count: 20
    seed: 2
  - generate: corridor
    count: 20
    seed: 2
  - generate: circle_crossing
    count: 20
    seed: 2
  - generate: square_crossing
    count: 20
    seed: 2
  - generate: crowdnav
    count: 100
    parameters: {phase: val}
