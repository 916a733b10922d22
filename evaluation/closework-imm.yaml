# The close-work suite on the joint estimator (evaluation/closework-estimator.yaml) with its
# interacting multiple model instead of its constant-velocity model: every tracker also has
# `estimator_model: imm` (docs/DESIGN.md 6.9), nothing else differs, so runs.csv compares row by
# row with evaluation/closework-results/ and with closework-estimator's. The estimator is told
# each sensor's noise as there: the clean frames 1 mm, a simulated camera its simulator's sigma.
# What it changes: EVALUATION.md, "The IMM as the estimator's model". Run with
# `sweepwatch eval evaluation/closework-imm.yaml -o OUT --no-reports` (about two minutes).
sweepwatch_suite: 1
name: closework-estimator-imm
scenarios:
  - ../scenarios/closework/cw01-walk-across-ur5-m1.yaml
  - ../scenarios/closework/cw02-walk-across-ur10e.yaml
  - ../scenarios/closework/cw03-walk-stop-ur5e.yaml
  - ../scenarios/closework/cw04-hammer-ur5-m1.yaml
  - ../scenarios/closework/cw05-hammer-ur10e.yaml
  - ../scenarios/closework/cw06-mixing-ur5e.yaml
  - ../scenarios/closework/cw07-mixing-ur10e.yaml
  - ../scenarios/closework/cw08-mixing-ur5-m9.yaml
  - ../scenarios/closework/cw09-raise-arm-ur5-m2.yaml
  - ../scenarios/closework/cw10-hammer-ur5-m8.yaml
  - ../scenarios/closework/cw11-walk-across-ur5-m2.yaml
  - ../scenarios/closework/cw12-walk-stop-ur10e.yaml
  - ../scenarios/closework/cw13-mixing-ur5-m1.yaml
  - ../scenarios/closework/cw14-walk-across-ur5e.yaml
  - ../scenarios/closework/cw15-lean-in-hammer-ur10e.yaml
  - ../scenarios/closework/cw16-reach-in-mixing-ur5e.yaml
  - ../scenarios/closework/cw17-hammer-into-ur5e.yaml
  - ../scenarios/closework/cw18-mixing-into-ur10e.yaml
  - ../scenarios/closework/cw19-walk-into-ur5-m1.yaml
  - ../scenarios/closework/cw20-reach-in-touch-ur5e.yaml
placements:
  - [0.0, 0.0]
trackers:   # told its sensor's noise: the clean frames' 1 mm, each simulated camera's own (as calibrated)
  - {name: clean, prediction: estimator, estimator_model: imm, noise: {torso: 0.001, limb: 0.001, extremity: 0.001}}
  - {name: camera-a, prediction: estimator, estimator_model: imm, camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0], seeds: [1]}
  - {name: camera-b-noisy, prediction: estimator, estimator_model: imm, camera: [-2.2, 1.5, 2.2], look_at: [0.0, 0.5, 1.0], noise_scale: 2.0, seeds: [2]}
dither: false
