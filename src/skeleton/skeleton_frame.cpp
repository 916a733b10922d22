#include "sweepwatch/skeleton/skeleton_frame.hpp"

#include <algorithm>

namespace sweepwatch {

void SkeletonFrame::observe(Joint j, const Eigen::Vector3d& p, float c) noexcept {
  JointState& s = joints[index(j)];
  s.position = p;
  s.confidence = std::clamp(c, 0.0F, 1.0F);
  s.status = JointStatus::Observed;
  s.mapped_to = j;
}

void SkeletonFrame::clear(Joint j) noexcept {
  JointState& s = joints[index(j)];
  s = JointState{};
  s.mapped_to = j;
}

void SkeletonFrame::transform(const Eigen::Isometry3d& T) noexcept {
  for (JointState& s : joints)
    if (s.present()) s.position = T * s.position;
}

std::size_t SkeletonFrame::count(JointStatus st) const noexcept {
  return static_cast<std::size_t>(
      std::count_if(joints.begin(), joints.end(), [st](const JointState& s) { return s.status == st; }));
}

}  // namespace sweepwatch
