# The dither test of evaluation/suite.yaml (10 runs per location, the hand from 0.40 m) with the
# joint estimator's interacting multiple model (`estimator_model: imm`, docs/DESIGN.md 6.9): one
# camera on the estimator, and two cameras fused. The one clean run is only there because a suite
# needs one. What it shows: EVALUATION.md, "The IMM as the estimator's model". Run with
# `sweepwatch eval evaluation/dither-imm.yaml -o OUT --no-reports` (about a minute).
sweepwatch_suite: 1
name: dither-imm
scenarios:
  - ../scenarios/fig7-still-robot-touched.yaml
trackers:
  - {name: clean}
dither:
  runs: 10
  variants:
    - {name: one camera with the estimator imm, prediction: estimator, estimator_model: imm}
    - {name: two cameras imm, cameras: 2, estimator_model: imm}
