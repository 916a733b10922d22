#pragma once
/// \file
/// The plausibility filter of §3.2: a frame whose measured segment lengths stray too far from
/// the body profile's nominal lengths is rejected as a whole. Beyond the paper, whose segments
/// leave the face unjudged: drop_wild_face_points() first removes a nose, eye or ear that lies
/// farther than kMaxHeadPointFromNeck_m from the neck (a single wild eye at 1e308 m was accepted,
/// collapsed the head frame and turned stops into clears: docs/DESIGN.md, 6.1). Also beyond the
/// paper, and only when chosen (PlausibilityRule::PerJoint): drop_wild_joints() keeps a rejected
/// frame by dropping the joints its out-of-tolerance segments implicate (docs/DESIGN.md 6.1).

#include <cstdint>
#include <string_view>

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

/// What the filter does with a frame that has a segment out of tolerance.
enum class PlausibilityRule : std::uint8_t {
  WholeFrame = 0,  ///< §3.2: the frame is rejected
  PerJoint,        ///< beyond the paper: drop_wild_joints(), the frame rejected only if that fails
};

/// "whole-frame" or "per-joint" (the names scenario files use).
const char* to_string(PlausibilityRule rule) noexcept;
/// Inverse of to_string(); false for an unknown name.
[[nodiscard]] bool plausibility_rule_from_name(std::string_view name, PlausibilityRule& out) noexcept;

/// drop_wild_joints() never drops more than this many joints from one frame: a frame that would
/// lose more (more than one limb's worth and one more) is rejected whole.
inline constexpr std::uint8_t kMaxWildJointsDropped = 4;

/// What drop_wild_joints() did.
struct [[nodiscard]] WildJointDrop {
  /// Accepted after dropping `joints`; otherwise the whole-frame rejection it was given (the frame
  /// then unchanged).
  FilterResult filter;
  std::uint8_t wild = 0;     ///< dropped ends of out-of-tolerance segments
  std::uint8_t beyond = 0;   ///< dropped because they hang beyond a dropped joint (wrist beyond elbow)
  std::uint32_t joints = 0;  ///< bit index(j) set for every joint dropped

  [[nodiscard]] bool kept() const noexcept { return filter.accepted(); }
  [[nodiscard]] bool dropped(Joint j) const noexcept { return (joints >> index(j) & 1U) != 0; }
};

/// The per-joint form of §3.2 (beyond the paper). `whole` is check_plausibility(frame) and must
/// be a rejection for length (anything else is returned unchanged, the frame untouched). Judging
/// every segment with both ends observed, a joint is *vouched for* by a segment within tolerance
/// that it ends — the neck and the hips only by a torso (neck–hip) segment. Then:
/// 1. a torso segment out of tolerance rejects the frame;
/// 2. for every other segment out of tolerance, its distal end is dropped and, when its proximal
///    end is not vouched for, that end too — unless that is the neck or a hip, which rejects the
///    frame (a wild shoulder has nothing but its upper arm to vouch for it);
/// 3. every observed joint beyond a dropped one along its limb (child(): elbow → wrist, knee →
///    ankle) is dropped: nothing connects it to the body any more;
/// 4. more than kMaxWildJointsDropped joints to drop rejects the frame;
/// 5. the segments are judged again; any still out of tolerance rejects the frame (cannot happen
///    by construction; checked all the same).
/// Kept, the frame has every dropped joint Missing (repair and the monitor's carry treat it as a
/// hidden joint); rejected, it is left as it was. Deterministic, allocation-free.
WildJointDrop drop_wild_joints(SkeletonFrame& frame, const BodyProfile& profile, const FilterResult& whole) noexcept;

/// Marks as missing every observed nose, eye or ear farther than kMaxHeadPointFromNeck_m from an
/// observed neck (infinitely far included): a wild point, not a head. §3.4's repair then treats
/// it as any hidden face point. Returns how many were dropped. Allocation-free.
[[nodiscard]] std::uint8_t drop_wild_face_points(SkeletonFrame& frame) noexcept;

}  // namespace sweepwatch
