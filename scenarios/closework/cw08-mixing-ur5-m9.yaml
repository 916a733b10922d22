sweepwatch_scenario: 1
name: cw08-mixing-ur5-m9
description: >
  A person standing still beside a moving arm: mixing batter on the UR5's +y side while it picks and
  places in front of them. Measured (sweepwatch truth: whole-body ground truth, the robot on its
  plan, no margin): no contact; closest approach 0.200 m at 4.100 s, l_hand to link 5, whose surface
  point there moves at 0.50 m/s; +0.150 m beyond the 5 cm margin. Held at any of its poses of the
  clip (every 0.2 s of it), the arm would come no closer than 0.200 m. Real motion: CMU 79_13
  "mixing batter", placed at (0.200, 1.651) m, yaw 0 deg. Robot: the real UR5 Movement 9 log,
  10-16.2 s of it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [0.200, 1.651, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No9_Singularity_Free_NoDist/log_q_actual.csv
      clip: [10, 16.2]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
