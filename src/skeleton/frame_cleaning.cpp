#include "sweepwatch/skeleton/frame_cleaning.hpp"

#include <cstdio>

namespace sweepwatch {

CleanResult clean_frame(SkeletonFrame& frame, const BodyProfile& profile) noexcept {
  CleanResult r;
  r.face_points_dropped = drop_wild_face_points(frame);
  r.filter = check_plausibility(frame, profile);
  if (r.filter.accepted()) r.repair = repair(frame, profile);
  return r;
}

std::string rejection_reason(const CleanResult& r) {
  switch (r.filter.status) {
    case FilterStatus::SegmentOutOfTolerance: return std::string(segment_name(r.filter.segment)) + " out of tolerance";
    case FilterStatus::NonFinitePosition: return "non-finite " + std::string(joint_name(r.filter.joint));
    case FilterStatus::Accepted: break;
  }
  return r.repair.ok() ? std::string() : std::string(to_string(r.repair.status));
}

std::string rejection_detail(const CleanResult& r) {
  if (r.filter.status != FilterStatus::SegmentOutOfTolerance) return rejection_reason(r);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %.3f m, nominal %.3f ± %.3f m", std::string(segment_name(r.filter.segment)).c_str(),
                r.filter.measured_m, r.filter.nominal_m, r.filter.tolerance_m);
  return buf;
}

}  // namespace sweepwatch
