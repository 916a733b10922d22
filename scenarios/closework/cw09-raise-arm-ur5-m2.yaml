sweepwatch_scenario: 1
name: cw09-raise-arm-ur5-m2
description: >
  A person turning, raising the right arm and bending down (1.5-4.8 s of the clip) on the UR5's -x
  side while its arm moves there. Measured (sweepwatch truth: whole-body ground truth, the robot on
  its plan, no margin): no contact; closest approach 0.090 m at 1.794 s, head to link 3, whose
  surface point there moves at 0.27 m/s; +0.040 m beyond the 5 cm margin. Held at any of its poses
  of the clip (every 0.2 s of it), the arm would come no closer than 0.089 m. Real motion: CMU
  131_01 "start, walk, stop" (bvh11 rescaling), placed at (-2.217, -1.600) m, yaw 0 deg. Robot: the
  real UR5 Movement 2 log, 8-12 s of it.
human:
  source: ../../data/mocap/bvh11/scaled_131_01.bvh
  clip: [1.5, 4.8]
  placement: {xyz: [-2.217, -1.600, 0.0], yaw_deg: 0}
  camera_rate: 27
robot:
  model: ur5
  base: {xyz: [0.0, 0.0, 0.8], yaw_deg: 0}
  margin: 0.05
  tasks:
    - name: task
      trajectory: ../../data/robot/ur5_recorded/Movement_No2/log_q_actual.csv
      clip: [8, 12]
monitor:
  grid: 0.01
  prediction: constant-velocity
  prediction_shift: 0.5
