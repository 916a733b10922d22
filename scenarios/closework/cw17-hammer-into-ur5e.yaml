sweepwatch_scenario: 1
name: cw17-hammer-into-ur5e
description: >
  Contact: a person walks up to the front (-x) of a UR5e and hammers a nail in the arm's path; its
  swing meets the head. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan,
  no margin): first contact at 4.312 s, head to link 5; 1 contact interval; deepest -0.030 m at
  4.616 s, head to link 5. Real motion: CMU 62_08 "hammering a nail", placed at (-0.396, 0.000) m,
  yaw 0 deg. Robot: a synthetic UR5e schedule (data/robot/synthetic/ur5e_pick_place: minimum-jerk
  moves between hand-set joint waypoints, not recorded), 0-8.1 s of it.
human:
  source: ../../data/mocap/cmu/62_08.bvh
  placement: {xyz: [-0.396, 0.000, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur5e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur5e_pick_place/log_q_actual.csv
      clip: [0, 8.1]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
