# The close-work suite (issue 12, part 6): people passing 5-30 cm from moving links, walking across
# the cell and through the arm's path, reaching and leaning into it, standing still beside a moving
# arm (cw01-cw16, no contact), and four that touch the moving arm (cw17-cw20); real CMU motion, the
# real UR5 logs and synthetic UR5e / UR10e schedules (scenarios/closework/, each description states
# its measured closest approach or first contact). Every person is placed as given: the
# closest approach is each scenario's measured fact, so this suite has no extra placements. Three
# trackers as in the default suite. Run with `sweepwatch eval evaluation/closework.yaml`.
sweepwatch_suite: 1
name: closework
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
trackers:
  - {name: clean}
  - {name: camera-a, camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0], seeds: [1]}
  - {name: camera-b-noisy, camera: [-2.2, 1.5, 2.2], look_at: [0.0, 0.5, 1.0], noise_scale: 2.0, seeds: [2]}
dither: false
