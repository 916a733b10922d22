#include "sweepwatch/io/inspection.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <vector>

#include "sweepwatch/skeleton/frame_cleaning.hpp"

namespace sweepwatch {

InspectionReport inspect(const Recording& rec, const BodyProfile& profile) {
  InspectionReport r;
  r.source = rec.source;
  r.format = rec.format;
  r.frames = rec.frames.size();
  r.nominal_rate_hz = rec.nominal_rate_hz;
  r.read_stats = rec.stats;
  std::set<std::uint32_t> cameras;
  std::set<std::uint32_t> people;
  std::vector<double> intervals;
  if (!rec.frames.empty()) {
    const auto [lo, hi] = std::minmax_element(rec.frames.begin(), rec.frames.end(),
                                              [](const SkeletonFrame& a, const SkeletonFrame& b) { return a.timestamp < b.timestamp; });
    r.duration_s = hi->timestamp - lo->timestamp;
  }
  const SkeletonFrame* prev = nullptr;
  for (const SkeletonFrame& f0 : rec.frames) {
    cameras.insert(f0.camera_id);
    people.insert(f0.person_id);
    if (f0.camera_id == rec.frames.front().camera_id && f0.person_id == rec.frames.front().person_id) {
      if (prev) intervals.push_back(f0.timestamp - prev->timestamp);
      prev = &f0;
    }
    for (Joint j : kAllJoints)
      if (f0[j].missing()) ++r.missing_per_joint[index(j)];
    SkeletonFrame f = f0;
    const CleanResult c = clean_frame(f, profile);
    if (!c.accepted()) {
      ++r.rejected_by_reason[rejection_reason(c)];
      continue;
    }
    ++r.frames_accepted;
    for (Joint j : kAllJoints)
      if (f[j].repaired()) ++r.repaired_by_mapping[std::string(joint_name(j)) + " -> " + std::string(joint_name(f[j].mapped_to))];
  }
  r.cameras = cameras.size();
  r.people = people.size();
  if (!intervals.empty()) {
    std::nth_element(intervals.begin(), intervals.begin() + static_cast<long>(intervals.size() / 2), intervals.end());
    const double median = intervals[intervals.size() / 2];
    if (median > 0.0) r.measured_rate_hz = 1.0 / median;
  }
  return r;
}

std::string format_inspection(const InspectionReport& r) {
  std::ostringstream o;
  char buf[256];
  o << "source:    " << r.source << " (" << r.format << ")\n";
  std::snprintf(buf, sizeof buf, "frames:    %zu over %.3f s, %zu camera(s), %zu person(s)\n", r.frames, r.duration_s, r.cameras, r.people);
  o << buf;
  if (r.nominal_rate_hz > 0.0) {
    std::snprintf(buf, sizeof buf, "rate:      %.3f Hz stated, %.3f Hz measured (median interval)\n", r.nominal_rate_hz, r.measured_rate_hz);
  } else {
    std::snprintf(buf, sizeof buf, "rate:      %.3f Hz measured (median interval)\n", r.measured_rate_hz);
  }
  o << buf;
  std::snprintf(buf, sizeof buf, "accepted:  %zu of %zu frames (%.1f %%) after filter (§3.2) and repair (§3.4)\n", r.frames_accepted,
                r.frames, r.frames ? 100.0 * static_cast<double>(r.frames_accepted) / static_cast<double>(r.frames) : 0.0);
  o << buf;
  o << "missing joints (frames without the joint):\n";
  for (Joint j : kAllJoints) {
    std::snprintf(buf, sizeof buf, "  %-11s %8zu\n", std::string(joint_name(j)).c_str(), r.missing_per_joint[index(j)]);
    o << buf;
  }
  o << "frames rejected, by reason:" << (r.rejected_by_reason.empty() ? " none\n" : "\n");
  for (const auto& [reason, n] : r.rejected_by_reason) {
    std::snprintf(buf, sizeof buf, "  %-32s %8zu\n", reason.c_str(), n);
    o << buf;
  }
  o << "joints repaired, by mapping (in accepted frames):" << (r.repaired_by_mapping.empty() ? " none\n" : "\n");
  for (const auto& [mapping, n] : r.repaired_by_mapping) {
    std::snprintf(buf, sizeof buf, "  %-32s %8zu\n", mapping.c_str(), n);
    o << buf;
  }
  if (r.read_stats.frames_without_person > 0) o << "tracker frames with nobody: " << r.read_stats.frames_without_person << "\n";
  for (const auto& [w, n] : r.read_stats.warnings) o << "warning: " << w << " (" << n << "x)\n";
  for (const auto& [w, n] : r.read_stats.rejected_by_reason) o << "lines rejected by the reader: " << w << " (" << n << "x)\n";
  return o.str();
}

}  // namespace sweepwatch
