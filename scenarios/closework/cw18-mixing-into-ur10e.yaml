sweepwatch_scenario: 1
name: cw18-mixing-into-ur10e
description: >
  Contact: a person mixing batter at a UR10e's pick side (-y), facing it (cw07 0.15 m closer),
  stands close enough for the arm to meet the right hand again and again. Measured (sweepwatch
  truth: whole-body ground truth, the robot on its plan, no margin): first contact at 2.272 s,
  r_hand to link 5; 5 contact intervals; deepest -0.030 m at 2.542 s, r_hand to link 6. Real motion:
  CMU 79_13 "mixing batter", placed at (-0.300, -1.659) m, yaw 180 deg. Robot: a synthetic UR10e
  schedule (data/robot/synthetic/ur10e_palletize: minimum-jerk moves between hand-set joint
  waypoints, not recorded), 0-6.2 s of it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [-0.300, -1.659, 0.0], yaw_deg: 180}
  camera_rate: 27
robot:
  model: ur10e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur10e_palletize/log_q_actual.csv
      clip: [0, 6.2]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
