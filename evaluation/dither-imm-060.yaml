# evaluation/dither-approach-060.yaml (the hand from 0.60 m, where the flicker no longer starts at
# the approach's first frames) with the joint estimator's interacting multiple model
# (`estimator_model: imm`, docs/DESIGN.md 6.9), two and three cameras fused. The one clean run is
# only there because a suite needs one. What it shows: EVALUATION.md, "The IMM as the estimator's
# model". Run with `sweepwatch eval evaluation/dither-imm-060.yaml -o OUT --no-reports` (about a minute).
sweepwatch_suite: 1
name: dither-approach-060-imm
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
    - {name: two cameras imm, cameras: 2, estimator_model: imm}
    - {name: three cameras imm, cameras: 3, estimator_model: imm}
