#pragma once
/// \file
/// Table II of the paper: per-frame milliseconds of each submodule over a run, beside the paper's
/// own figures — the one place those figures are written (`kPaperTableII`).

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sweepwatch {

/// Mean and standard deviation, plus the tail, of one timing column (ms).
struct TimingStats {
  double mean = 0.0;
  double stddev = 0.0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  std::size_t count = 0;
};

/// Table II of the paper for one run: boundary curve, surface sweep, collision check, total raw,
/// total with outliers removed (samples above mean + 3σ of the raw total dropped), frames rejected.
struct TimingSummary {
  TimingStats filter_repair, curves, sweep, check, total, total_without_outliers;
  std::size_t frames_rejected = 0;
};

/// Mean, sample standard deviation, median, p99 and maximum of `samples` (all zero when empty).
TimingStats timing_stats(std::vector<double> samples);

/// One figure of the paper's Table II: mean and standard deviation, ms per frame.
struct PaperTiming {
  double mean_ms = 0.0;
  double stddev_ms = 0.0;
};

/// The paper's Table II, its mean row (the paper times no filter and repair).
struct PaperTableII {
  PaperTiming curves, sweep, check, total, total_without_outliers;
};
inline constexpr PaperTableII kPaperTableII{
    .curves = {1.33, 2.72}, .sweep = {1.45, 3.04}, .check = {5.60, 4.55}, .total = {14.08, 61.53}, .total_without_outliers = {8.56, 4.94}};

/// One run's Table II as text (`sweepwatch run`): mean, std, median, p99 and max per submodule,
/// the paper's mean / std beside, then the frames rejected.
std::string format_timing_summary(const TimingSummary& t);

/// The paper's Table II layout over several runs (`sweepwatch demo`): one row per run, mean / std
/// of each submodule and the frames rejected, then the paper's mean row.
std::string format_timing_table(const std::vector<std::pair<std::string, TimingSummary>>& runs);

}  // namespace sweepwatch
