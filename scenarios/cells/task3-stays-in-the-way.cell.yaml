sweepwatch_cell: 1
name: task3-stays-in-the-way-cell
description: >
  The live cell of scenarios/task3-stays-in-the-way-collision.yaml: the same robot, base, margin,
  schedule and monitor settings, one camera whose frames arrive in world coordinates (what
  `sweepwatch play` sends), the schedule's clock started by the robot's first joint state.
  `sweepwatch play ../task3-stays-in-the-way-collision.yaml --to udp://127.0.0.1:7400` drives it.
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
  prediction: constant-velocity
  prediction_shift: 0.5
cameras:
  - id: 0
    T_world_camera: {xyz: [0.0, 0.0, 0.0], yaw_deg: 0}
    rate: 27
input: udp://127.0.0.1:7400
allow: [127.0.0.1]
outputs: [udp://127.0.0.1:7401]
clock: {epoch: first-robot-state}
robot_state_timeout: 0.1
# `sweepwatch play` sends the plan's exact joint velocities, so the scale read from them needs no
# allowance for noise; a real controller's velocities do: measure their error and set it here.
robot_place: {velocity_noise: 0}
