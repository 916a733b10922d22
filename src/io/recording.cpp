#include "sweepwatch/io/recording.hpp"

#include <algorithm>

namespace sweepwatch {

std::size_t ReadStats::rejected() const noexcept {
  std::size_t n = 0;
  for (const auto& [reason, count] : rejected_by_reason) n += count;
  return n;
}

void joint_positions_at(const Recording& rec, double t, std::array<Eigen::Vector3d, kJointCount>& out) noexcept {
  const auto& f = rec.frames;
  const auto it = std::upper_bound(f.begin(), f.end(), t, [](double v, const SkeletonFrame& s) { return v < s.timestamp; });
  if (it == f.begin() || it == f.end()) {
    const SkeletonFrame& s = it == f.begin() ? f.front() : f.back();
    for (Joint j : kAllJoints) out[index(j)] = s[j].position;
    return;
  }
  const SkeletonFrame& b = *it;
  const SkeletonFrame& a = *(it - 1);
  const double w = (t - a.timestamp) / (b.timestamp - a.timestamp);
  for (Joint j : kAllJoints) out[index(j)] = (1.0 - w) * a[j].position + w * b[j].position;
}

}  // namespace sweepwatch
