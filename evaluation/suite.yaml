# The evaluation suite: every bundled scenario (real CMU motion, real UR5 trajectories) at two
# extra placements of the person, once as clean frames and through the simulated tracker from
# two camera poses, at the default and at twice the default noise. Outcomes come from the ground
# truth of each run, never from a label: moving the person can turn a contact run into a clear
# one and back. Run with `sweepwatch eval evaluation/suite.yaml`.
sweepwatch_suite: 1
name: default
scenarios:
  - ../scenarios/fig7-still-robot-touched.yaml
  - ../scenarios/task1-mixing-across-clear.yaml
  - ../scenarios/task1-mixing-across-collision.yaml
  - ../scenarios/task2-hammering-in-front-clear.yaml
  - ../scenarios/task2-hammering-in-front-collision.yaml
  - ../scenarios/task3-walks-out-of-the-way-clear.yaml
  - ../scenarios/task3-stays-in-the-way-collision.yaml
placements:          # extra horizontal offset of the person, metres
  - [0.0, 0.0]
  - [0.10, 0.0]
trackers:
  - {name: clean}
  - {name: camera-a, camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0], seeds: [1]}
  - {name: camera-b-noisy, camera: [-2.2, 1.5, 2.2], look_at: [0.0, 0.5, 1.0], noise_scale: 2.0, seeds: [2]}
  # Issue 13: the joint estimator with camera a alone, and fusing cameras a and b (as above), and a
  # third one high up on the far side of the person.
  - {name: estimator-camera-a, prediction: estimator, camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0], seeds: [1]}
  - name: two-cameras
    cameras:
      - {camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0]}
      - {camera: [-2.2, 1.5, 2.2], look_at: [0.0, 0.5, 1.0], noise_scale: 2.0}
    seeds: [1]
  - name: three-cameras
    cameras:
      - {camera: [2.0, 2.5, 1.8], look_at: [0.0, 0.5, 1.0]}
      - {camera: [-2.2, 1.5, 2.2], look_at: [0.0, 0.5, 1.0], noise_scale: 2.0}
      - {camera: [-0.5, 3.8, 2.4], look_at: [0.0, 0.5, 1.0]}
    seeds: [1]
dither:
  runs: 10
  variants:   # issue 13: the side camera alone (today's monitor, then the estimator), and fused with more
    - {name: one camera}
    - {name: one camera with the estimator, prediction: estimator}
    - {name: two cameras, cameras: 2}
    - {name: three cameras, cameras: 3}
