sweepwatch_cell: 1
name: two-walkers-pass-ur5-cell
description: >
  The live cell of scenarios/people/two-walkers-pass-ur5.yaml (issue 13, several people): the same
  robot, base, margin, schedule and monitor settings, one camera whose frames arrive in world
  coordinates (what `sweepwatch play` sends), up to four people told apart by where they are (the
  scenario's max(4, people)), the schedule's clock started by the robot's first joint state.
  `sweepwatch play ../people/two-walkers-pass-ur5.yaml --to udp://127.0.0.1:7400` drives it.
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No1/log_q_actual.csv
      clip: [16.5, 19.8]
  schedule_end: 4.0
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
  max_people: 4
cameras:
  - id: 0
    T_world_camera: {xyz: [0.0, 0.0, 0.0], yaw_deg: 0}
    rate: 27
input: udp://127.0.0.1:7400
allow: [127.0.0.1]
outputs: [udp://127.0.0.1:7401]
clock: {epoch: first-robot-state}
robot_state_timeout: 0.1
# `sweepwatch play` sends the plan's exact joint velocities (see task3-stays-in-the-way.cell.yaml).
robot_place: {velocity_noise: 0}
