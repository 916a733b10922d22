sweepwatch_scenario: 1
name: cw11-walk-across-ur5-m2
description: >
  Walking across the cell: a person walks past the UR5's -x side as its arm reaches out to that
  side. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan, no margin): no
  contact; closest approach 0.250 m at 1.060 s, l_upper_arm to link 5, whose surface point there
  moves at 0.28 m/s; +0.200 m beyond the 5 cm margin. Held at any of its poses of the clip (every
  0.2 s of it), the arm would come no closer than 0.229 m. Real motion: CMU 07_01 "walk", placed at
  (-1.911, 0.000) m, yaw 0 deg. Robot: the real UR5 Movement 2 log, 8.5-11.8 s of it.
human:
  source: ../../data/mocap/cmu/07_01.bvh
  placement: {xyz: [-1.911, 0.000, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No2/log_q_actual.csv
      clip: [8.5, 11.8]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
