# CrowdNav's test: its 500 test cases (Chen et al., ICRA 2019; crowd_nav/test.py runs
# env.case_size['test'] = 500 of them), each with CrowdNav's own humans (docs/scenes.md,
# `crowdnav`). `dbugsim benchmark scenarios/suites/crowdnav.yaml --out DIR` runs it.
suite: crowdnav
scenes:
  - generate: crowdnav
    count: 500
