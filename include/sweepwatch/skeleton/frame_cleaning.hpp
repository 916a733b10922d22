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

  [[nodiscard]] bool accepted() const noexcept { return filter.accepted() && repair.ok(); }
};

/// Drops wild face points, filters `frame`, and repairs it in place when the filter accepts it.
/// Allocation-free.
CleanResult clean_frame(SkeletonFrame& frame, const BodyProfile& profile) noexcept;

/// Short reason for a rejected frame, grouped for counting: "r_forearm out of tolerance",
/// "non-finite l_wrist", "neck missing". Empty when accepted.
std::string rejection_reason(const CleanResult& r);

/// Detailed reason with the figures: "r_forearm 0.612 m, nominal 0.250 ± 0.150 m".
std::string rejection_detail(const CleanResult& r);

}  // namespace sweepwatch
