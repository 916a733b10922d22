# The dither test of evaluation/suite.yaml (Table I, from 0.40 m) with 50 seeds per location
# instead of 10, for the side camera alone and for two cameras: ten seeds say little (a location's
# band has an sd often larger than its mean; EVALUATION.md, "Dither test", "Session 13"). The one
# run is only there because a suite needs one.
# Run with `sweepwatch eval evaluation/dither-50-seeds.yaml -o OUT --no-reports` (about 2 minutes).
sweepwatch_suite: 1
name: dither-50-seeds
scenarios:
  - ../scenarios/fig7-still-robot-touched.yaml
placements:
  - [0.0, 0.0]
trackers:
  - {name: clean}
dither:
  runs: 50
  variants:
    - {name: one camera}
    - {name: two cameras, cameras: 2}
