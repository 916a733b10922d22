sweepwatch_scenario: 1
name: cw13-mixing-ur5-m1
description: >
  A person standing still beside a moving arm: mixing batter on the UR5's +x side, facing it, while
  the arm sweeps that side. Measured (sweepwatch truth: whole-body ground truth, the robot on its
  plan, no margin): no contact; closest approach 0.055 m at 2.558 s, r_hand to link 5, whose surface
  point there moves at 0.76 m/s; +0.005 m beyond the 5 cm margin. Held at any of its poses of the
  clip (every 0.2 s of it), the arm would come no closer than 0.036 m. Real motion: CMU 79_13
  "mixing batter", placed at (1.421, 0.000) m, yaw -90 deg. Robot: the real UR5 Movement 1 log,
  16-22.2 s of it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [1.421, 0.000, 0.0], yaw_deg: -90}
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No1/log_q_actual.csv
      clip: [16, 22.2]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
