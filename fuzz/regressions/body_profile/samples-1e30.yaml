# sweepwatch body profile: segment lengths and tolerances in metres (README.md, "Body profile")
sweepwatch_body_profile: 1
name: default-adult
segments:
  neck: {nominal: 0.2, tolerance: 0.15, stddev: 0, samples: 1e30}
  r_upper_arm: {nominal: 0.29, tolerance: 0.1, stddev: 0, samples: 0}
  l_upper_arm: {nominal: 0.29, tolerance: 0.1, stddev: 0, samples: 0}
  r_forearm: {nominal: 0.25, tolerance: 0.15, stddev: 0, samples: 0}
  l_forearm: {nominal: 0.25, tolerance: 0.15, stddev: 0, samples: 0}
  r_torso: {nominal: 0.46, tolerance: 0.1, stddev: 0, samples: 0}
  l_torso: {nominal: 0.46, tolerance: 0.1, stddev: 0, samples: 0}
  r_thigh: {nominal: 0.42, tolerance: 0.1, stddev: 0, samples: 0}
  l_thigh: {nominal: 0.42, tolerance: 0.1, stddev: 0, samples: 0}
  r_shin: {nominal: 0.41, tolerance: 0.15, stddev: 0, samples: 0}
  l_shin: {nominal: 0.41, tolerance: 0.15, stddev: 0, samples: 0}
dimensions:
  neck_right_torso: [-0.07, -0.08, 0]
  neck_left_torso: [-0.07, 0.08, 0]
  crotch_torso: [0.6, 0, 0]
  head_right_head: [-0.2, 0.15, 0]
  head_left_head: [0.2, 0.15, 0]
  arm_half_width: 0.05
  hand_half_width: 0.05
  hand_length: 0.08
  leg_half_width: 0.08
  foot_half_width: 0.06
  torso_half_depth: 0.12
  head_half_depth: 0.11
  nose_ahead_of_ears: 0.09
  nose_above_neck: 0.2
  nose_ahead_of_neck: 0.06
