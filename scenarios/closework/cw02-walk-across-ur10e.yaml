sweepwatch_scenario: 1
name: cw02-walk-across-ur10e
description: >
  Walking across the cell: a person walks past the front (-x side) of a UR10e while its extended arm
  swings across the front. Measured (sweepwatch truth: whole-body ground truth, the robot on its
  plan, no margin): no contact; closest approach 0.120 m at 1.218 s, torso to link 6, whose surface
  point there moves at 1.11 m/s; +0.070 m beyond the 5 cm margin. Held at any of its poses of the
  clip (every 0.2 s of it), the arm would come no closer than 0.044 m. Real motion: CMU 07_01
  "walk", placed at (-0.794, 0.000) m, yaw 180 deg. Robot: a synthetic UR10e schedule
  (data/robot/synthetic/ur10e_palletize: minimum-jerk moves between hand-set joint waypoints, not
  recorded), 3.6-6.9 s of it.
human:
  source: ../../data/mocap/cmu/07_01.bvh
  placement: {xyz: [-0.794, 0.000, 0.0], yaw_deg: 180}
  camera_rate: 27
robot:
  model: ur10e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur10e_palletize/log_q_actual.csv
      clip: [3.6, 6.9]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
