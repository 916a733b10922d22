sweepwatch_scenario: 1
name: task3-stays-in-the-way-two-cameras
description: >
  task3-stays-in-the-way-collision seen by two simulated cameras (the evaluation's cameras a and
  b, each with the tracker simulator's noise, dropouts and occlusion by the arm), fused by the
  joint estimator. Camera 1 captures 9 ms (a quarter period) after camera 0, so their frames
  alternate, and still do when camera 1's arrive 20 ms late (the lossy-link test).
  The scenario of the live cell task3-two-cameras.cell.yaml beside it.
human:
  source: ../../data/mocap/cmu/79_13.bvh
  placement: {xyz: [-1.03, 0.35, 0.0], yaw_deg: 90}
  camera_rate: 27
  cameras:
    - {camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0], seed: 1}
    - {camera: [-2.2, 1.5, 2.2], look_at: [0.0, 0.5, 1.0], start_offset: 0.009, seed: 2}
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No2/log_q_actual.csv
      clip: [6.0, 12.0]
monitor:
  grid: 0.01
  prediction: estimator
  prediction_shift: 0.5
  # Four periods at 27 Hz, not the default three: with one camera left (the other's host gone),
  # two of its frames refused in a row (wild points at the arm's edge) leave three periods without
  # an accepted frame, which the default would already call `no data`.
  stale_timeout: 0.148
