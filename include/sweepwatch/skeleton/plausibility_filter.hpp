#pragma once
/// \file
/// The plausibility filter of §3.2: a frame whose measured segment lengths stray too far from
/// the body profile's nominal lengths is rejected as a whole. Beyond the paper, whose segments
/// leave the face unjudged: drop_wild_face_points() first removes a nose, eye or ear that lies
/// farther than kMaxHeadPointFromNeck_m from the neck (a single wild eye at 1e308 m was accepted,
/// collapsed the head frame and turned stops into clears: docs/DESIGN.md, 6.1).

#include <cstdint>

#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// Outcome of the filter for one frame.
enum class [[nodiscard]] FilterStatus : std::uint8_t {
  Accepted = 0,
  SegmentOutOfTolerance,  ///< a measured segment length is outside nominal ± tolerance
  NonFinitePosition,      ///< an observed joint has a NaN or infinite coordinate
};

/// No face point of an adult lies this far from the neck (nose to neck is ~0.2 m, the crown
/// ~0.3 m): farther is a wild point, not a head.
inline constexpr double kMaxHeadPointFromNeck_m = 0.5;

/// The filter's verdict and, when rejected, why. Lengths in metres.
struct [[nodiscard]] FilterResult {
  FilterStatus status = FilterStatus::Accepted;
  Segment segment = Segment::Neck;  ///< the segment furthest outside its tolerance (when rejected for length)
  Joint joint = Joint::Nose;        ///< the joint with a non-finite position (NonFinitePosition)
  double measured_m = 0.0;
  double nominal_m = 0.0;
  double tolerance_m = 0.0;
  std::uint8_t segments_checked = 0;  ///< segments with both ends observed

  [[nodiscard]] bool accepted() const noexcept { return status == FilterStatus::Accepted; }
};

/// Judges the segments of §3.2 whose two ends are both observed; segments with a missing end are
/// left to repair. Rejects when |measured − nominal| > tolerance for any segment, reporting the
/// one with the largest excess over its tolerance. Allocation-free.
FilterResult check_plausibility(const SkeletonFrame& frame, const BodyProfile& profile) noexcept;

/// Marks as missing every observed nose, eye or ear farther than kMaxHeadPointFromNeck_m from an
/// observed neck (infinitely far included): a wild point, not a head. §3.4's repair then treats
/// it as any hidden face point. Returns how many were dropped. Allocation-free.
[[nodiscard]] std::uint8_t drop_wild_face_points(SkeletonFrame& frame) noexcept;

}  // namespace sweepwatch
