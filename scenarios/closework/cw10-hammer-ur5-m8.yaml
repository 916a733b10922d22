sweepwatch_scenario: 1
name: cw10-hammer-ur5-m8
description: >
  A person walks up to the UR5's +x side and hammers a nail beside it while it picks and places on
  that side. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan, no margin):
  no contact; closest approach 0.110 m at 6.440 s, torso to link 5, whose surface point there moves
  at 0.24 m/s; +0.060 m beyond the 5 cm margin. Held at any of its poses of the clip (every 0.2 s of
  it), the arm would come no closer than 0.073 m. Real motion: CMU 62_08 "hammering a nail", placed
  at (0.518, 0.600) m, yaw 180 deg. Robot: the real UR5 Movement 8 log, 6.0-13.5 s of it.
human:
  source: ../../data/mocap/cmu/62_08.bvh
  placement: {xyz: [0.518, 0.600, 0.0], yaw_deg: 180}
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No8_Singularity_Free_1/log_q_actual.csv
      clip: [6.0, 13.5]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
