# The dither test of evaluation/suite.yaml with the hand starting 0.60 m from each point instead
# of 0.40 m: with two and three cameras the flicker starts at the 0.40 m approach's first frames
# (EVALUATION.md, "Dither test"), so the band there is cut off by where the approach begins; this
# one shows where it starts. The one run is only there because a suite needs one.
# Run with `sweepwatch eval evaluation/dither-approach-060.yaml -o OUT --no-reports`.
sweepwatch_suite: 1
name: dither-approach-060
scenarios:
  - ../scenarios/fig7-still-robot-touched.yaml
placements:
  - [0.0, 0.0]
trackers:
  - {name: clean}
dither:
  runs: 10
  approach_from: 0.60
  variants:
    - {name: one camera}
    - {name: one camera with the estimator, prediction: estimator}
    - {name: two cameras, cameras: 2}
    - {name: three cameras, cameras: 3}
