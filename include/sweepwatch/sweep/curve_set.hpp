#pragma once
/// \file
/// Boundary curves of one pose: polylines of points, each curve open or closed. Human and robot
/// poses alike are curve sets; two poses of one body have the same layout, so segment k of a
/// curve at t_k matches segment k of the same curve at t_k+1 (§3.5).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace sweepwatch {

/// One curve: points [first, first + count) of the set; closed curves also join last to first.
struct Curve {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  bool closed = false;

  /// Number of segments: count − 1, or count when closed.
  [[nodiscard]] std::uint32_t segments() const noexcept {
    if (count < 2) return 0;
    return closed ? count : count - 1;
  }
};

/// Points (world frame, metres) and, per point, the label of the segment that starts there
/// (a human body part and segment, or a robot link).
struct CurveSet {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::uint32_t> labels;
  std::vector<Curve> curves;

  /// Same curves with the same point counts: the precondition for sweeping between two poses.
  [[nodiscard]] bool same_layout(const CurveSet& other) const noexcept;
  /// True when every point is finite.
  [[nodiscard]] bool all_finite() const noexcept;
};

}  // namespace sweepwatch
