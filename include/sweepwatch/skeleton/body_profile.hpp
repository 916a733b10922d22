#pragma once
/// \file
/// A body profile: the nominal segment lengths and tolerances of the plausibility filter (§3.2)
/// and the body dimensions of the boundary curves (§3.3), for one person or a default adult.

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "sweepwatch/skeleton/joint.hpp"

namespace sweepwatch {

/// What the filter knows about one segment. Lengths in metres.
struct SegmentLimits {
  double nominal_m = 0.0;    ///< expected length
  double tolerance_m = 0.0;  ///< |measured − nominal| above this rejects the frame
  double stddev_m = 0.0;     ///< standard deviation seen by calibration (0: not calibrated)
  std::size_t samples = 0;   ///< frames calibration measured it in (0: not calibrated)
};

/// Dimensions used to place boundary points around the skeleton (§3.3). Points are given in the
/// torso frame (x down the torso, y to the person's left, z forward out of the chest, origin at
/// the neck) or in the head frame (x from right to left, y up, z forward, origin at the nose).
struct BodyDimensions {
  Eigen::Vector3d neck_right_torso{-0.07, -0.08, 0.0};  ///< BP7, eq. 8
  Eigen::Vector3d neck_left_torso{-0.07, 0.08, 0.0};    ///< BP10, eq. 9
  Eigen::Vector3d crotch_torso{0.6, 0.0, 0.0};          ///< BP22, eq. 10
  /// BP8 and BP9 (eqs 16, 17): the head's sides, ±0.11 m across the nose (the ground truth's head
  /// sphere radius, `HumanCapsuleRadii::head`; an adult head is about 0.155 m broad, ANSUR II), 0.15
  /// m above it (the top of the head). Until issue 12 they were ±0.20 m: a head 0.40 m broad, which
  /// put links passing 0.16 m beside the truth's head inside the margin (EVALUATION.md, "Close work").
  Eigen::Vector3d head_right_head{-0.11, 0.15, 0.0};
  Eigen::Vector3d head_left_head{0.11, 0.15, 0.0};
  double arm_half_width_m = 0.05;    ///< shoulder/elbow boundary points either side of the joint
  double hand_half_width_m = 0.05;   ///< wrist boundary points
  /// The tracked wrist is not the fingertip: the hand's boundary points sit this far beyond the
  /// wrist along the forearm (0 puts them at the wrist, as in the paper).
  double hand_length_m = 0.08;
  double leg_half_width_m = 0.08;    ///< hip/knee boundary points
  double foot_half_width_m = 0.06;   ///< ankle boundary points
  double torso_half_depth_m = 0.12;  ///< side profile: chest/back offset along u_z
  double head_half_depth_m = 0.11;   ///< side profile: face/back of head offset along h_z
  /// Nose approximation (§3.3): ahead of the ears' midpoint along u_z, when no eye is seen.
  double nose_ahead_of_ears_m = 0.09;
  /// Nose approximation when no eye or ear is seen: above the neck along −u_x, and ahead along u_z.
  double nose_above_neck_m = 0.20;
  double nose_ahead_of_neck_m = 0.06;
};

/// Everything sweepwatch assumes about the person's body.
struct BodyProfile {
  std::string name = "default-adult";
  std::array<SegmentLimits, kSegmentCount> segments{};
  BodyDimensions dimensions{};

  [[nodiscard]] SegmentLimits& operator[](Segment s) noexcept { return segments[index(s)]; }
  [[nodiscard]] const SegmentLimits& operator[](Segment s) const noexcept { return segments[index(s)]; }
};

/// The profile shipped with sweepwatch: adult segment lengths (nose–neck 0.20, upper arm 0.29,
/// forearm 0.25, neck–hip 0.46, thigh 0.42, shin 0.41 m) with tolerances wide enough for adults of
/// 1.55–1.95 m: 0.10 m on torso, upper arms and thighs, 0.15 m on the extremity segments.
BodyProfile default_adult_profile();

/// Reads a profile written by save_body_profile() (YAML). Throws InputError naming file, line
/// and field for a missing or malformed field, a non-positive length or tolerance.
BodyProfile load_body_profile(const std::filesystem::path& path);

/// Writes the profile as YAML (format documented in README.md, "Body profile").
void save_body_profile(const BodyProfile& profile, const std::filesystem::path& path);

}  // namespace sweepwatch
