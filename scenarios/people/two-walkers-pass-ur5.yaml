sweepwatch_scenario: 1
name: two-walkers-pass-ur5
description: >
  Two people walk past each other beside the UR5 (issue 13, several people): one walks the cell's
  +x side in -y (as cw01), the other 0.55 m farther out in +y; they pass each other (necks 0.55 m
  apart) in front of the robot at 1.33 s while its arm swings on that side. The camera delivers
  both clean at 27 Hz, each under a track id that is not its index here. Real motion: CMU 07_01 "walk" for both, the second
  turned by 180 deg. Robot: the real UR5 Movement 1 log, 16.5-19.8 s of it.
humans:
  - id: walker-out
    source: ../../data/mocap/cmu/07_01.bvh
    placement: {xyz: [0.559, 0.000, 0.0], yaw_deg: 0}
  - id: walker-back
    source: ../../data/mocap/cmu/07_01.bvh
    placement: {xyz: [2.169, 0.000, 0.0], yaw_deg: 180}
tracking:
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
