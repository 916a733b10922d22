sweepwatch_scenario: 1
name: cw03-walk-stop-ur5e
description: >
  A person walks along the working side (-x) of a UR5e, past its place and pick stations, and stops
  beside it while it keeps picking and placing. Measured (sweepwatch truth: whole-body ground truth,
  the robot on its plan, no margin): no contact; closest approach 0.200 m at 5.664 s, torso to link
  6, whose surface point there moves at 0.72 m/s; +0.150 m beyond the 5 cm margin. Held at any of
  its poses of the clip (every 0.2 s of it), the arm would come no closer than 0.193 m. Real motion:
  CMU 131_01 "start, walk, stop" (bvh11 rescaling), placed at (-1.382, 0.000) m, yaw 0 deg. Robot: a
  synthetic UR5e schedule (data/robot/synthetic/ur5e_pick_place: minimum-jerk moves between hand-set
  joint waypoints, not recorded), 3.0-11.9 s of it.
human:
  source: ../../data/mocap/bvh11/scaled_131_01.bvh
  placement: {xyz: [-1.382, 0.000, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur5e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur5e_pick_place/log_q_actual.csv
      clip: [3.0, 11.9]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
