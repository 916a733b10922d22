#include "sweepwatch/skeleton/body_continuity.hpp"

#include <algorithm>
#include <cmath>

namespace sweepwatch {

ContinuityResult BodyContinuity::judge(const SkeletonFrame& frame) const noexcept {
  ContinuityResult r;
  double smallest_excess = std::numeric_limits<double>::infinity();  // displacement − limit
  for (std::size_t i = 0; i < kTrunkJoints.size(); ++i) {
    const JointState& j = frame[kTrunkJoints[i]];
    const Seen& s = seen_[i];
    if (j.status != JointStatus::Observed || !std::isfinite(s.time) || !j.position.allFinite()) continue;
    const double dt = std::max(0.0, frame.timestamp - s.time);
    const double limit = settings_.max_trunk_speed_mps * dt + settings_.allowance_m;
    const double moved = (j.position - s.position).norm();
    ++r.compared;
    if (moved - limit < smallest_excess) {
      smallest_excess = moved - limit;
      r.jump_m = moved;
      r.limit_m = limit;
    }
  }
  r.same_body = r.compared == 0 || smallest_excess <= 0.0;
  return r;
}

void BodyContinuity::remember(const SkeletonFrame& frame) noexcept {
  for (std::size_t i = 0; i < kTrunkJoints.size(); ++i) {
    // Only what this frame observed: a joint hidden for a second would be allowed metres of
    // motion, and the least-moved joint would let a swap through.
    const JointState& j = frame[kTrunkJoints[i]];
    seen_[i] = j.status == JointStatus::Observed && j.position.allFinite() ? Seen{j.position, frame.timestamp} : Seen{};
  }
}

void BodyContinuity::reset() noexcept { seen_.fill(Seen{}); }

}  // namespace sweepwatch
