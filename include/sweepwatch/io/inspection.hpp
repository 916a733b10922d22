#pragma once
/// \file
/// What a person wants to know about a recording before trusting it (`sweepwatch inspect`).

#include <array>
#include <cstddef>
#include <map>
#include <string>

#include "sweepwatch/io/recording.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"

namespace sweepwatch {

struct InspectionReport {
  std::string source;
  std::string format;
  std::size_t frames = 0;
  std::size_t cameras = 0;
  std::size_t people = 0;
  double duration_s = 0.0;       ///< last − first timestamp
  double nominal_rate_hz = 0.0;  ///< from the file or the caller (0 unknown)
  double measured_rate_hz = 0.0; ///< 1 / median frame interval of the first (camera, person)
  std::array<std::size_t, kJointCount> missing_per_joint{};
  std::size_t frames_accepted = 0;
  std::map<std::string, std::size_t> rejected_by_reason;  ///< filter and repair rejections
  std::map<std::string, std::size_t> repaired_by_mapping; ///< "r_wrist -> r_elbow" → count
  ReadStats read_stats;
};

/// Runs filter and repair (§3.2, §3.4) over every frame (on copies) and counts what happened.
InspectionReport inspect(const Recording& recording, const BodyProfile& profile);

/// Plain-text rendering for a terminal.
std::string format_inspection(const InspectionReport& report);

}  // namespace sweepwatch
