sweepwatch_scenario: 1
name: cw16-reach-in-mixing-ur5e
description: >
  Reaching into the robot's path: a person mixes batter at a UR5e's pick station, facing it, the
  hands in space the arm occupies at other times, while the arm is away at its place station and
  swings back. Measured (sweepwatch truth: whole-body ground truth, the robot on its plan, no
  margin): no contact; closest approach 0.089 m at 4.818 s, l_hand to link 6, whose surface point
  there moves at 0.70 m/s; +0.039 m beyond the 5 cm margin. Held at any of its poses of the clip
  (every 0.2 s of it), the arm would meet the person, 0.055 m deep at 6.2 s of the clip: the person
  is in the arm's path, only not when the arm is there. Real motion: CMU 79_13 "mixing batter",
  placed at (-1.050, -0.750) m, yaw 124 deg. Robot: a synthetic UR5e schedule
  (data/robot/synthetic/ur5e_pick_place: minimum-jerk moves between hand-set joint waypoints, not
  recorded), 4.0-10.2 s of it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [-1.050, -0.750, 0.0], yaw_deg: 124}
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
