sweepwatch_scenario: 1
name: cw14-walk-across-ur5e
description: >
  Walking across the cell: a person walks past the front (-x) of a UR5e as it swings from its pick
  to its place station. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan,
  no margin): no contact; closest approach 0.300 m at 0.990 s, l_upper_arm to link 6, whose surface
  point there moves at 0.30 m/s; +0.250 m beyond the 5 cm margin. Held at any of its poses of the
  clip (every 0.2 s of it), the arm would come no closer than 0.227 m. Real motion: CMU 07_01
  "walk", placed at (-1.637, 0.000) m, yaw 0 deg. Robot: a synthetic UR5e schedule
  (data/robot/synthetic/ur5e_pick_place: minimum-jerk moves between hand-set joint waypoints, not
  recorded), 3.5-6.8 s of it.
human:
  source: ../../data/mocap/cmu/07_01.bvh
  placement: {xyz: [-1.637, 0.000, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur5e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur5e_pick_place/log_q_actual.csv
      clip: [3.5, 6.8]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
