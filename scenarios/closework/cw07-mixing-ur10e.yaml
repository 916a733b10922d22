sweepwatch_scenario: 1
name: cw07-mixing-ur10e
description: >
  A person standing still beside a moving arm: mixing batter at a UR10e's pick side (-y), facing it,
  while it picks there and swings away. Measured (sweepwatch truth: whole-body ground truth, the
  robot on its plan, no margin): no contact; closest approach 0.120 m at 2.542 s, r_hand to link 6,
  whose surface point there moves at 0.40 m/s; +0.070 m beyond the 5 cm margin. Held at any of its
  poses of the clip (every 0.2 s of it), the arm would come no closer than 0.092 m. Real motion: CMU
  79_13 "mixing batter", placed at (-0.300, -1.812) m, yaw 180 deg. Robot: a synthetic UR10e
  schedule (data/robot/synthetic/ur10e_palletize: minimum-jerk moves between hand-set joint
  waypoints, not recorded), 0-6.2 s of it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [-0.300, -1.812, 0.0], yaw_deg: 180}
  camera_rate: 27
robot:
  model: ur10e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur10e_palletize/log_q_actual.csv
      clip: [0, 6.2]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
