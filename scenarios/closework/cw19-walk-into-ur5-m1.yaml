sweepwatch_scenario: 1
name: cw19-walk-into-ur5-m1
description: >
  Contact: a person walks across the cell into the UR5's arm swinging on its +x side (cw01 0.21 m
  closer). Measured (sweepwatch truth: whole-body ground truth, the robot on its plan, no margin):
  first contact at 1.468 s, r_upper_arm to link 5; 1 contact interval; deepest -0.050 m at 1.506 s,
  r_upper_arm to link 5. Real motion: CMU 07_01 "walk", placed at (0.352, 0.000) m, yaw 0 deg.
  Robot: the real UR5 Movement 1 log, 16.5-19.8 s of it.
human:
  source: ../../data/mocap/cmu/07_01.bvh
  placement: {xyz: [0.352, 0.000, 0.0], yaw_deg: 0}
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
