#pragma once
/// \file
/// A recording: the frames read from one source, and what the reader had to say about it.

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// What a reader noticed besides the frames themselves.
struct ReadStats {
  /// Lines or frames dropped by a lenient (stream) reader, keyed by reason; strict readers throw.
  std::map<std::string, std::size_t> rejected_by_reason;
  /// Things a person should know (e.g. "several untracked people: kept the first"), each once
  /// with its count.
  std::map<std::string, std::size_t> warnings;
  /// Tracker frames that contained nobody.
  std::size_t frames_without_person = 0;

  [[nodiscard]] std::size_t rejected() const noexcept;
  void reject(const std::string& reason) { ++rejected_by_reason[reason]; }
  void warn(const std::string& what) { ++warnings[what]; }
};

/// Frames from one source, in time order per (camera, person), positions in metres.
struct Recording {
  std::string source;               ///< file or folder it came from
  std::string format;               ///< "sweepwatch-jsonl", "openpose-json", "coco17-json", "bvh", "upper-body-text"
  double nominal_rate_hz = 0.0;     ///< frame rate stated by the file or the caller; 0 when unknown
  std::vector<SkeletonFrame> frames;
  ReadStats stats;
};

/// Joint positions of `recording` at time t: linear between the two frames around t, the first or
/// last frame's outside its span. Meant for clean recordings (missing joints stay NaN).
/// Requires at least one frame.
void joint_positions_at(const Recording& recording, double t, std::array<Eigen::Vector3d, kJointCount>& out) noexcept;

}  // namespace sweepwatch
