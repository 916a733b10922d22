#include "sweepwatch/skeleton/plausibility_filter.hpp"

#include <cmath>

namespace sweepwatch {

FilterResult check_plausibility(const SkeletonFrame& frame, const BodyProfile& profile) noexcept {
  FilterResult r;
  for (Joint j : kAllJoints) {
    const JointState& s = frame[j];
    if (s.observed() && !s.position.allFinite()) {
      r.status = FilterStatus::NonFinitePosition;
      r.joint = j;
      return r;
    }
  }
  double worst_excess = 0.0;
  for (Segment seg : kAllSegments) {
    const Bone ends = segment_ends(seg);
    const JointState& a = frame[ends.from];
    const JointState& b = frame[ends.to];
    if (!a.observed() || !b.observed()) continue;
    ++r.segments_checked;
    const SegmentLimits& lim = profile[seg];
    const double measured = (a.position - b.position).norm();
    const double excess = std::abs(measured - lim.nominal_m) - lim.tolerance_m;
    if (excess > worst_excess) {
      worst_excess = excess;
      r.status = FilterStatus::SegmentOutOfTolerance;
      r.segment = seg;
      r.measured_m = measured;
      r.nominal_m = lim.nominal_m;
      r.tolerance_m = lim.tolerance_m;
    }
  }
  return r;
}

std::uint8_t drop_wild_face_points(SkeletonFrame& frame) noexcept {
  const JointState& neck = frame[Joint::Neck];
  if (!neck.observed() || !neck.position.allFinite()) return 0;
  std::uint8_t dropped = 0;
  for (Joint j : {Joint::Nose, Joint::REye, Joint::LEye, Joint::REar, Joint::LEar}) {
    if (!frame[j].observed()) continue;
    // |p − neck| > limit, written so that a coordinate of 1e308 (whose squared norm overflows)
    // is far, and a NaN is left to the filter's non-finite check.
    const Eigen::Vector3d d = frame[j].position - neck.position;
    if (d.cwiseAbs().maxCoeff() > kMaxHeadPointFromNeck_m || d.norm() > kMaxHeadPointFromNeck_m) {
      frame.clear(j);
      ++dropped;
    }
  }
  return dropped;
}

}  // namespace sweepwatch
