sweepwatch_scenario: 1
name: cw12-walk-stop-ur10e
description: >
  Walking across the robot's path: a person walks across the front of a UR10e's cell, through space
  its arm occupies at other times, and stops beside it. Measured (sweepwatch truth: whole-body
  ground truth, the robot on its plan, no margin): no contact; closest approach 0.080 m at 6.122 s,
  torso to link 6, whose surface point there moves at 0.89 m/s; +0.030 m beyond the 5 cm margin.
  Held at any of its poses of the clip (every 0.2 s of it), the arm would meet the person, 0.107 m
  deep at 2.2 s of the clip: the person is in the arm's path, only not when the arm is there. Real
  motion: CMU 131_01 "start, walk, stop" (bvh11 rescaling), placed at (-0.860, 0.000) m, yaw 180
  deg. Robot: a synthetic UR10e schedule (data/robot/synthetic/ur10e_palletize: minimum-jerk moves
  between hand-set joint waypoints, not recorded), 5.0-13.8 s of it.
human:
  source: ../../data/mocap/bvh11/scaled_131_01.bvh
  placement: {xyz: [-0.860, 0.000, 0.0], yaw_deg: 180}
  camera_rate: 27
robot:
  model: ur10e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur10e_palletize/log_q_actual.csv
      clip: [5.0, 13.8]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
