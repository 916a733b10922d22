#pragma once
/// \file
/// The upper-body text format of the Human_Assembly_Data set (OpenPose + RealSense D415): one row
/// per frame, 18 whitespace-separated numbers in metres in the camera frame: left wrist xyz,
/// right wrist xyz, left elbow xyz, right elbow xyz, left shoulder xyz, right shoulder xyz.
/// The neck is synthesised as the shoulders' midpoint; every other joint is missing.

#include <cstdint>
#include <filesystem>

#include "sweepwatch/io/recording.hpp"

namespace sweepwatch {

struct UpperBodyTextOptions {
  double rate_hz = 0.0;  ///< required (> 0): the format carries no time
  std::uint32_t camera_id = 0;
};

/// Throws InputError naming file, line and field (e.g. "r_elbow.y") on a row with the wrong
/// number of values (a truncated line), a non-number, NaN or Inf, or an empty file.
Recording read_upper_body_text(const std::filesystem::path& path, const UpperBodyTextOptions& options);

}  // namespace sweepwatch
