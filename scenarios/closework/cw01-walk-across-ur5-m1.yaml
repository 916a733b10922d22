sweepwatch_scenario: 1
name: cw01-walk-across-ur5-m1
description: >
  Walking across the cell: a person walks straight past the UR5's +x side while its arm swings on
  that side. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan, no margin):
  no contact; closest approach 0.150 m at 1.516 s, r_upper_arm to link 5, whose surface point there
  moves at 0.78 m/s; +0.100 m beyond the 5 cm margin. Held at any of its poses of the clip (every
  0.2 s of it), the arm would come no closer than 0.093 m. Real motion: CMU 07_01 "walk", placed at
  (0.559, 0.000) m, yaw 0 deg. Robot: the real UR5 Movement 1 log, 16.5-19.8 s of it.
human:
  source: ../../data/mocap/cmu/07_01.bvh
  placement: {xyz: [0.559, 0.000, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No1/log_q_actual.csv
      clip: [16.5, 19.8]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
