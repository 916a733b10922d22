sweepwatch_scenario: 1
name: cw20-reach-in-touch-ur5e
description: >
  Contact: a person mixing batter at a UR5e's pick station, facing it (cw16 0.19 m closer): the
  returning arm meets the left hand, then the torso. Measured (sweepwatch truth: whole-body ground
  truth, the robot on its plan, no margin): first contact at 4.766 s, l_hand to link 6; 2 contact
  intervals; deepest -0.020 m at 5.264 s, torso to link 5. Real motion: CMU 79_13 "mixing batter",
  placed at (-0.939, -0.601) m, yaw 124 deg. Robot: a synthetic UR5e schedule
  (data/robot/synthetic/ur5e_pick_place: minimum-jerk moves between hand-set joint waypoints, not
  recorded), 4.0-10.2 s of it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [-0.939, -0.601, 0.0], yaw_deg: 124}
  camera_rate: 27
robot:
  model: ur5e
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/synthetic/ur5e_pick_place/log_q_actual.csv
      clip: [4.0, 10.2]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
