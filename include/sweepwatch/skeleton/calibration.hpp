#pragma once
/// \file
/// Calibration of a body profile from a recording (§3.2, Fig. 3): per segment the mean and
/// standard deviation of the measured length, a tolerance of k·σ clamped to [floor, ceiling],
/// and the histogram of the measurements.

#include <array>
#include <cstddef>
#include <filesystem>
#include <vector>

#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

struct CalibrationOptions {
  double k_sigma = 3.0;          ///< tolerance = k · σ ...
  double tolerance_floor_m = 0.02;    ///< ... but at least this (trackers are never better than ~2 cm) ...
  double tolerance_ceiling_m = 0.15;  ///< ... and at most this (wider would accept wild points)
  std::size_t histogram_bins = 30;
};

/// Histogram of one segment's measured lengths. Empty when the segment was never measured.
struct SegmentHistogram {
  double min_m = 0.0;
  double bin_width_m = 0.0;
  std::vector<std::size_t> counts;
};

struct Calibration {
  BodyProfile profile;  ///< `base` with the measured segments replaced
  std::array<SegmentHistogram, kSegmentCount> histograms{};
};

/// Measures every segment whose two ends are observed in a frame. Segments never measured keep
/// the values of `base` (samples = 0). Throws std::invalid_argument for k ≤ 0, floor > ceiling
/// or zero bins.
Calibration calibrate(const std::vector<SkeletonFrame>& frames, const BodyProfile& base, const CalibrationOptions& options = {});

/// CSV: segment,bin_low_m,bin_high_m,count — one row per bin of every measured segment.
void write_histograms_csv(const Calibration& calibration, const std::filesystem::path& path);

/// SVG image of the histograms (one panel per measured segment, nominal ± tolerance marked),
/// viewable in any browser.
void write_histograms_svg(const Calibration& calibration, const std::filesystem::path& path);

}  // namespace sweepwatch
