sweepwatch_scenario: 1
name: cw05-hammer-ur10e
description: >
  A person walks up to the front (-x) of a UR10e and hammers a nail there while the arm swings over
  the front. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan, no margin):
  no contact; closest approach 0.250 m at 5.326 s, head to link 6, whose surface point there moves
  at 1.04 m/s; +0.200 m beyond the 5 cm margin. Held at any of its poses of the clip (every 0.2 s of
  it), the arm would come no closer than 0.255 m. Real motion: CMU 62_08 "hammering a nail", placed
  at (-1.150, 0.000) m, yaw 0 deg. Robot: a synthetic UR10e schedule
  (data/robot/synthetic/ur10e_palletize: minimum-jerk moves between hand-set joint waypoints, not
  recorded), 0-8.1 s of it.
human:
  source: ../../data/mocap/cmu/62_08.bvh
  placement: {xyz: [-1.150, 0.000, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur10e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur10e_palletize/log_q_actual.csv
      clip: [0, 8.1]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
