sweepwatch_cell: 1
name: task3-two-cameras-cell
description: >
  The live cell of scenarios/cells/task3-stays-in-the-way-two-cameras.yaml: the robot, base, margin,
  schedule and monitor settings of task3-stays-in-the-way.cell.yaml, and two cameras whose frames
  the joint estimator fuses, each at its own timestamp (their frames arrive in world
  coordinates: what `sweepwatch play` sends; their noise is the tracker simulator's, as the
  scenario's). When one camera falls silent the other keeps the verdicts going; when both do,
  `no data` within the stale timeout.
  `sweepwatch play task3-stays-in-the-way-two-cameras.yaml --to udp://127.0.0.1:7400` drives it.
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No2/log_q_actual.csv
      clip: [6.0, 12.0]
  schedule_end: 10.0
monitor:
  grid: 0.01
  prediction: estimator
  prediction_shift: 0.5
  # Four periods at 27 Hz, not the default three: with one camera left (the other's host gone),
  # two of its frames refused in a row (wild points at the arm's edge) leave three periods without
  # an accepted frame, which the default would already call `no data`.
  stale_timeout: 0.148
cameras:
  - id: 0
    T_world_camera: {xyz: [0.0, 0.0, 0.0], yaw_deg: 0}
    rate: 27
    noise: {torso: 0.008, limb: 0.012, extremity: 0.020}
  - id: 1
    T_world_camera: {xyz: [0.0, 0.0, 0.0], yaw_deg: 0}
    rate: 27
    noise: {torso: 0.008, limb: 0.012, extremity: 0.020}
input: udp://127.0.0.1:7400
allow: [127.0.0.1]
outputs: [udp://127.0.0.1:7401]
clock: {epoch: first-robot-state}
robot_state_timeout: 0.1
robot_place: {velocity_noise: 0}
