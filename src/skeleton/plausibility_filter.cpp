#include "sweepwatch/skeleton/plausibility_filter.hpp"

#include <array>
#include <cmath>
#include <optional>

namespace sweepwatch {
namespace {

bool is_torso_segment(Segment s) noexcept { return s == Segment::RTorso || s == Segment::LTorso; }
bool is_torso_joint(Joint j) noexcept { return j == Joint::Neck || j == Joint::RHip || j == Joint::LHip; }

}  // namespace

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

const char* to_string(PlausibilityRule rule) noexcept {
  switch (rule) {
    case PlausibilityRule::WholeFrame: return "whole-frame";
    case PlausibilityRule::PerJoint: return "per-joint";
  }
  return "whole-frame";
}

bool plausibility_rule_from_name(std::string_view name, PlausibilityRule& out) noexcept {
  for (PlausibilityRule r : {PlausibilityRule::WholeFrame, PlausibilityRule::PerJoint}) {
    if (name == to_string(r)) {
      out = r;
      return true;
    }
  }
  return false;
}

WildJointDrop drop_wild_joints(SkeletonFrame& frame, const BodyProfile& profile, const FilterResult& whole) noexcept {
  WildJointDrop d;
  d.filter = whole;
  if (whole.status != FilterStatus::SegmentOutOfTolerance) return d;
  // Every judged segment's verdict; who is vouched for by a segment within tolerance.
  std::array<bool, kSegmentCount> failing{};
  std::array<bool, kJointCount> vouched{};
  for (Segment seg : kAllSegments) {
    const Bone ends = segment_ends(seg);
    const JointState& a = frame[ends.from];
    const JointState& b = frame[ends.to];
    if (!a.observed() || !b.observed()) continue;
    const SegmentLimits& lim = profile[seg];
    failing[index(seg)] = std::abs((a.position - b.position).norm() - lim.nominal_m) > lim.tolerance_m;
    if (failing[index(seg)]) continue;
    if (is_torso_segment(seg) || !is_torso_joint(ends.from)) vouched[index(ends.from)] = true;
    if (is_torso_segment(seg) || !is_torso_joint(ends.to)) vouched[index(ends.to)] = true;
  }
  std::array<bool, kJointCount> drop{};
  std::array<bool, kJointCount> implicated{};
  for (Segment seg : kAllSegments) {
    if (!failing[index(seg)]) continue;
    if (is_torso_segment(seg)) return d;  // rule 1
    const Bone ends = segment_ends(seg);
    implicated[index(ends.from)] = implicated[index(ends.to)] = true;
    drop[index(ends.to)] = true;  // rule 2
    if (!vouched[index(ends.from)]) {
      if (is_torso_joint(ends.from)) return d;
      drop[index(ends.from)] = true;
    }
  }
  // Rule 3: the rest of the limb beyond each dropped joint.
  for (Joint j : kAllJoints) {
    if (!drop[index(j)]) continue;
    for (std::optional<Joint> c = child(j); c; c = child(*c))
      if (frame[*c].observed()) drop[index(*c)] = true;
  }
  std::uint8_t wild = 0;
  std::uint8_t beyond = 0;
  std::uint32_t joints = 0;
  for (Joint j : kAllJoints) {
    if (!drop[index(j)] || !frame[j].observed()) continue;
    ++(implicated[index(j)] ? wild : beyond);
    joints |= 1U << index(j);
  }
  if (wild + beyond > kMaxWildJointsDropped) return d;  // rule 4
  const SkeletonFrame before = frame;
  for (Joint j : kAllJoints)
    if ((joints >> index(j) & 1U) != 0) frame.clear(j);
  const FilterResult after = check_plausibility(frame, profile);  // rule 5
  if (!after.accepted()) {
    frame = before;
    return d;
  }
  d.filter = after;
  d.wild = wild;
  d.beyond = beyond;
  d.joints = joints;
  return d;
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
