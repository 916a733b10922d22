#pragma once
/// \file
/// The plausibility filter of §3.2: a frame whose measured segment lengths stray too far from
/// the body profile's nominal lengths is rejected as a whole.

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

}  // namespace sweepwatch
