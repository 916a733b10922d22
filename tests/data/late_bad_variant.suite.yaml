# Its last run is refused: the variant's estimator_model over a scenario on the constant-velocity
# prediction (cli.eval_refuses_a_late_bad_variant_before_any_run: before the first run is computed).
sweepwatch_suite: 1
scenarios: [../../scenarios/fig7-still-robot-touched.yaml]
trackers:
  - {name: clean}
  - {name: late, estimator_model: imm}
dither: false
