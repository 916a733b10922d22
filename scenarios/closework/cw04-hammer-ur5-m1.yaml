sweepwatch_scenario: 1
name: cw04-hammer-ur5-m1
description: >
  A person walks up to the UR5's +y side and hammers a nail beside it while the arm sweeps that
  side. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan, no margin): no
  contact; closest approach 0.080 m at 5.542 s, l_hand to link 6, whose surface point there moves at
  0.65 m/s; +0.030 m beyond the 5 cm margin. Held at any of its poses of the clip (every 0.2 s of
  it), the arm would come no closer than 0.067 m. Real motion: CMU 62_08 "hammering a nail", placed
  at (0.000, 0.702) m, yaw -90 deg. Robot: the real UR5 Movement 1 log, 2-10 s of it.
human:
  source: ../../data/mocap/cmu/62_08.bvh
  placement: {xyz: [0.000, 0.702, 0.0], yaw_deg: -90}
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No1/log_q_actual.csv
      clip: [2, 10]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
