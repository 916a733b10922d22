sweepwatch_cell: 1
name: task3-stays-in-the-way-dds-cell
description: >
  task3-stays-in-the-way.cell.yaml over DDS (Fast DDS, ROS 2 names) instead of UDP: skeleton
  frames on rt/sweepwatch/skeleton_frames and joint states on rt/joint_states in, the verdict on
  rt/sweepwatch/verdict (with rt/sweepwatch/stop and rt/sweepwatch/speed_scale) out, all on DDS
  domain 0 over loopback only. `sweepwatch play ../task3-stays-in-the-way-collision.yaml --to dds:0`
  drives it, `sweepwatch listen --from dds:0` hears it.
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
input: dds:0
outputs: [dds:0]
# DDS sends and listens on this interface only, discovers its peers by unicast (no multicast).
dds:
  interface: 127.0.0.1
  peers: [127.0.0.1]
clock: {epoch: first-robot-state}
robot_state_timeout: 0.1
# `sweepwatch play` sends the plan's exact joint velocities, so the scale read from them needs no
# allowance for noise; a real controller's velocities do: measure their error and set it here.
robot_place: {velocity_noise: 0}
