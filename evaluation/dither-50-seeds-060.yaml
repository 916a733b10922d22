# The dither test of evaluation/dither-approach-060.yaml (the hand from 0.60 m) with 50 seeds per location
# instead of 10, for two cameras: ten seeds say little (a location's
# band has an sd often larger than its mean; EVALUATION.md, "Dither test", "Session 13"). The one
# run is only there because a suite needs one.
# Run with `sweepwatch eval evaluation/dither-50-seeds-060.yaml -o OUT --no-reports` (about 2 minutes).
sweepwatch_suite: 1
name: dither-50-seeds-060
scenarios:
  - ../scenarios/fig7-still-robot-touched.yaml
placements:
  - [0.0, 0.0]
trackers:
  - {name: clean}
dither:
  runs: 50
  approach_from: 0.60
  variants:
    - {name: two cameras, cameras: 2}
