# Part of evaluation/suite.yaml (same placements and trackers, two of its scenarios): its runs
# have the names, and must have the figures, of those rows of evaluation/results/runs.csv.
sweepwatch_suite: 1
name: small
scenarios:
  - ../../../scenarios/fig7-still-robot-touched.yaml
  - ../../../scenarios/task1-mixing-across-collision.yaml
placements:
  - [0.0, 0.0]
  - [0.10, 0.0]
trackers:
  - {name: clean}
  - {name: camera-a, camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0], seeds: [1]}
dither: false
