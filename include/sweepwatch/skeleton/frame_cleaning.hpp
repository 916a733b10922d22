#pragma once
/// \file
/// The first two stages of every frame, in the paper's order (§3.2, §3.4): the plausibility
/// filter judges what the tracker saw, then repair fills in what it did not see.

#include <string>

#include "sweepwatch/skeleton/plausibility_filter.hpp"
#include "sweepwatch/skeleton/repair.hpp"

namespace sweepwatch {

/// Outcome of cleaning one frame.
struct [[nodiscard]] CleanResult {
  FilterResult filter;
  RepairResult repair;  ///< only meaningful when the filter accepted
  std::uint8_t face_points_dropped = 0;  ///< wild face points removed before the filter (drop_wild_face_points)
  /// PlausibilityRule::PerJoint (the monitor only): joints dropped by drop_wild_joints, as the
  /// ends of out-of-tolerance segments and as the joints beyond them along their limb.
  std::uint8_t wild_joints_dropped = 0;
  std::uint8_t joints_dropped_beyond = 0;
  std::uint32_t joints_dropped = 0;  ///< both kinds: bit index(j) set for each

  [[nodiscard]] bool accepted() const noexcept { return filter.accepted() && repair.ok(); }
};

/// Drops wild face points, filters `frame` by the paper's whole-frame rule, and repairs it in place
/// when the filter accepts it (the per-joint rule needs the monitor's carry of hidden joints:
/// Monitor). Allocation-free.
CleanResult clean_frame(SkeletonFrame& frame, const BodyProfile& profile) noexcept;

/// Short reason for a rejected frame, grouped for counting: "r_forearm out of tolerance",
/// "non-finite l_wrist", "neck missing". Empty when accepted.
std::string rejection_reason(const CleanResult& r);

/// Detailed reason with the figures: "r_forearm 0.612 m, nominal 0.250 ± 0.150 m".
std::string rejection_detail(const CleanResult& r);

}  // namespace sweepwatch
