sweepwatch_scenario: 1
name: cw06-mixing-ur5e
description: >
  A person standing still beside a moving arm: mixing batter in front (-x) of a UR5e, facing it,
  while it swings between its pick and place stations. Measured (sweepwatch truth: whole-body ground
  truth, the robot on its plan, no margin): no contact; closest approach 0.060 m at 1.650 s, r_hand
  to link 6, whose surface point there moves at 0.72 m/s; +0.010 m beyond the 5 cm margin. Held at
  any of its poses of the clip (every 0.2 s of it), the arm would come no closer than 0.019 m. Real
  motion: CMU 79_13 "mixing batter", placed at (-1.356, 0.000) m, yaw 90 deg. Robot: a synthetic
  UR5e schedule (data/robot/synthetic/ur5e_pick_place: minimum-jerk moves between hand-set joint
  waypoints, not recorded), 2.0-8.2 s of it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [-1.356, 0.000, 0.0], yaw_deg: 90}
  camera_rate: 27
robot:
  model: ur5e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur5e_pick_place/log_q_actual.csv
      clip: [2.0, 8.2]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
