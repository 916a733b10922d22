#pragma once
/// \file
/// The documented range of every monitor setting that bears on safety (README.md, "Settings and
/// their ranges"). Outside them a setting is refused, by the scenario loader with its file, line
/// and field, and by the Monitor's constructor: a stale timeout of 1e300 s would hold `clear`
/// through any gap, a 1 m safety margin costs minutes per frame. The ranges are wide enough for
/// every cell the README describes and tight enough that a cycle stays bounded.

#include <string>

#include "sweepwatch/core/value_range.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/sweep/voxel_grid.hpp"

namespace sweepwatch {

inline constexpr ValueRange kGridSpacingRange{kMinGridSpacing_m, kMaxGridSpacing_m, "m"};
/// Blind for longer than this is never `clear`; the scenario also holds it to a few camera
/// periods (kMaxStaleTimeoutPeriods).
inline constexpr ValueRange kStaleTimeoutRange{0.0, 0.5, "s", true};
inline constexpr double kMaxStaleTimeoutPeriods = 5.0;
/// The reaction (reaction.hpp). The camera period follows the camera rate's range (10–240 Hz).
inline constexpr ValueRange kReactionCameraPeriodRange{0.0, 0.1, "s", true};
inline constexpr ValueRange kReactionCycleRange{0.0, 0.5, "s"};
inline constexpr ValueRange kIntrusionRange{0.0, 0.3, "m"};  ///< the robot margin's range
inline constexpr ValueRange kHumanSpeedRange{0.0, 5.0, "m/s", true};
inline constexpr ValueRange kResumeAfterRange{0.0, 10.0, "s"};
inline constexpr ValueRange kSpeedRampUpRange{0.0, 100.0, "1/s", true};
/// A robot's stop: UR arms stop in 0.1–0.6 s from full speed; 5 s and 5 m bound any cell arm.
inline constexpr ValueRange kStoppingTimeRange{0.0, 5.0, "s", true};
inline constexpr ValueRange kStoppingDistanceRange{0.0, 5.0, "m"};
inline constexpr ValueRange kStoppingReferenceSpeedRange{0.0, 10.0, "m/s", true};
/// The checker looks at every robot voxel within the margin of a human voxel (cost grows with
/// its cube): larger margins belong in the robot's sweep (`robot.margin`), paid once offline.
inline constexpr ValueRange kSafetyMarginRange{0.0, 0.10, "m"};
inline constexpr ValueRange kTimeToleranceRange{0.0, 0.5, "s"};
inline constexpr ValueRange kPredictionShiftRange{0.0, 2.0, "s", true};
/// ISO 13855's approach speed is 1.6 m/s (walking) to 2.0 m/s (hand); 5 m/s is a sprint.
inline constexpr ValueRange kMaxPredictionSpeedRange{0.0, 5.0, "m/s", true};
inline constexpr ValueRange kLimbHorizonRange{0.0, 2.0, "s", true};
inline constexpr ValueRange kVelocityTimeConstantRange{0.0, 1.0, "s", true};
/// The estimator's uncertainty margin (uncertainty_margin.hpp): a few standard deviations, and a
/// margin no larger than the checker's safety margin may be (the human sweep's workspace).
inline constexpr ValueRange kUncertaintySigmasRange{0.0, 5.0, ""};
inline constexpr ValueRange kMaxUncertaintyMarginRange{0.0, 0.10, "m"};
inline constexpr ValueRange kCarryHiddenRange{0.0, 2.0, "s"};
inline constexpr ValueRange kCarryNearRobotRange{0.0, 1.0, "m"};

/// The first setting outside its range, as "monitor.FIELD: WORDS (got V)" with the scenario
/// file's key; empty when every setting is inside.
[[nodiscard]] std::string monitor_settings_problem(const MonitorSettings& settings);

}  // namespace sweepwatch
