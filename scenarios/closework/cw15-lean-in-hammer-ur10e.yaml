sweepwatch_scenario: 1
name: cw15-lean-in-hammer-ur10e
description: >
  Leaning into the arm's path: a person walks up to the front (-x) of a UR10e and hammers a nail,
  bending into space the arm occupies at other times, while it swings across the front. Measured
  (sweepwatch truth: whole-body ground truth, the robot on its plan, no margin): no contact; closest
  approach 0.120 m at 3.976 s, head to link 6, whose surface point there moves at 0.57 m/s; +0.070 m
  beyond the 5 cm margin. Held at any of its poses of the clip (every 0.2 s of it), the arm would
  meet the person, 0.038 m deep at 3.4 s of the clip: the person is in the arm's path, only not when
  the arm is there. Real motion: CMU 62_08 "hammering a nail", placed at (-0.675, 0.500) m, yaw 0
  deg. Robot: a synthetic UR10e schedule (data/robot/synthetic/ur10e_palletize: minimum-jerk moves
  between hand-set joint waypoints, not recorded), 2.0-10.1 s of it.
human:
  source: ../../data/mocap/cmu/62_08.bvh
  placement: {xyz: [-0.675, 0.500, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur10e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur10e_palletize/log_q_actual.csv
      clip: [2.0, 10.1]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
