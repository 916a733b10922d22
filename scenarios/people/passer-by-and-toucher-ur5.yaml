sweepwatch_scenario: 1
name: passer-by-and-toucher-ur5
description: >
  Two people in the cell of Fig. 7 (issue 13, several people): one walks past 2.5 m out from
  4.5 s on and leaves (beyond leave_distance it no longer counts once unseen), the other walks up to the still UR5 and
  raises a hand into it, as in fig7-still-robot-touched. The cell stops for the toucher's predicted
  contact while the passer-by is clear. Real motion: CMU 07_01 "walk" and CMU 131_01 "start, walk,
  stop" (bvh11 rescaling); the UR5's home pose is the first pose of the real Movement 8.
humans:
  - id: passer-by
    source: ../../data/mocap/cmu/07_01.bvh
    placement: {xyz: [2.5, 0.0, 0.0], yaw_deg: 0}
    start_time: 4.5
  - id: toucher
    source: ../../data/mocap/bvh11/scaled_131_01.bvh
    placement: {xyz: [-0.2, 1.3, 0.0], yaw_deg: 0}
tracking:
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: home
      hold: [2.181644, -2.135257, -1.745248, 0.275869, -6.021429, -0.000178]
      duration: 9.0
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
  leave_distance: 2.0
