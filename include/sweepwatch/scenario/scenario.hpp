#pragma once
/// \file
/// A scenario (YAML, format in README.md "Scenarios"): the human source and its placement in the
/// cell, the robot model, base pose and task schedule, and the monitor settings. Paths in the file
/// are relative to the file.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweepwatch/core/value_range.hpp"
#include "sweepwatch/io/hierarchy_motion.hpp"
#include "sweepwatch/io/recording.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/sim/tracker_simulator.hpp"

namespace sweepwatch {

/// The documented ranges of the scenario's own settings (README.md, "Settings and their ranges";
/// the monitor's are in monitor/setting_ranges.hpp). A camera at 3e38 Hz or a clock at 1e15 s
/// (where a camera period is below the double's resolution) would make the replay loop without
/// end; a 10 m robot margin would take gigabytes.
/// From 10 Hz: the default stale timeout of three periods must stay within kStaleTimeoutRange.
inline constexpr ValueRange kCameraRateRange{10.0, 240.0, "Hz"};
inline constexpr ValueRange kSourceRateRange{1.0, 1000.0, "Hz"};
inline constexpr ValueRange kRobotMarginRange{0.0, 0.30, "m"};
/// Start times and every task's end: ±11.6 days, where a double still resolves 2e-10 s.
inline constexpr ValueRange kScenarioTimeRange{-1e6, 1e6, "s"};
inline constexpr ValueRange kHoldDurationRange{0.0, 3600.0, "s", true};
/// From the first camera frame to the last: the replay emits at most span × rate events.
inline constexpr double kMaxScenarioSpan_s = 3600.0;
inline constexpr ValueRange kTrackerNoiseRange{0.0, 0.5, "m"};
/// A sensor's noise as the joint estimator is told it (`human.noise`, a cell's `cameras[i].noise`):
/// > 0, since the estimator weighs each measurement by its inverse.
inline constexpr ValueRange kMeasurementNoiseRange{0.0, 0.5, "m", true};
inline constexpr ValueRange kOcclusionEdgeRange{0.0, 1.0, "m"};
inline constexpr ValueRange kProbabilityRange{0.0, 1.0, ""};
/// `human.cameras[i]`: how late a camera's frames arrive, and when its first frame is taken after
/// the clip's start.
inline constexpr ValueRange kCameraLatencyRange{0.0, 0.5, "s"};
inline constexpr ValueRange kCameraStartOffsetRange{0.0, 1.0, "s"};

/// One person of a scenario's `humans:` list (issue 13): its id and its motion, placed in the cell
/// and on the scenario clock as Scenario::human is.
/// `monitor.max_people` (a whole number) and `monitor.leave_distance` (PeopleSettings).
inline constexpr ValueRange kMaxPeopleRange{1.0, static_cast<double>(kMaxPeople), ""};
inline constexpr ValueRange kLeaveDistanceRange{0.0, 100.0, "m", true};

struct ScenarioPerson {
  std::string id;
  Recording human;
  HierarchyMotion hierarchy;
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path file;
  /// The human as recorded, placed in the cell, on the scenario clock (full rate; the ground
  /// truth's input).
  Recording human;
  /// Every point of the recording's hierarchy (a BVH source's joints and End Sites), placed,
  /// clipped and timed as `human`, one frame per frame of it; without frames for sources that
  /// have only the 18 points. The whole-body ground truth's input.
  HierarchyMotion human_hierarchy;
  /// `humans:` (issue 13): the first person's id (`human` and `human_hierarchy` are that person),
  /// and every further person in the file's order. Empty for the one-person form (`human:`).
  std::string human_id;
  std::vector<ScenarioPerson> more_people;
  /// What the monitor receives: `human` at the camera rate, or, when the scenario has a
  /// `human.tracker` section, what the simulated tracker reports. With several people, the first
  /// person's frames of camera 0; every person's frames are in `camera_deliveries`.
  Recording camera;
  std::optional<TrackerModel> tracker;
  /// `human.noise` (`tracking.noise`): the recording's own position noise when no tracker is
  /// simulated, what the joint estimator is told of it; unset: the tracker simulator's σ.
  std::optional<CameraNoise> source_noise;
  TrackerStats tracker_stats;  ///< of `tracker`, or of camera 0 of `cameras`
  /// `human.cameras` (issue 13): several simulated cameras, ids 0, 1, ... in the file's order; what
  /// they deliver, in order of arrival, and per camera what each simulator did. `camera` holds
  /// camera 0's frames; the replay feeds the monitor every delivery (several cameras need
  /// monitor.prediction: estimator).
  std::vector<TrackerModel> cameras;
  std::vector<CameraDelivery> camera_deliveries;
  std::vector<TrackerStats> camera_stats;
  double camera_rate_hz = 0.0;
  RobotModel robot;
  /// Added to every link radius when the robot's sweep is built (not in the ground truth): the
  /// cheap way to a safety margin, paid once offline instead of per human voxel.
  double robot_margin_m = 0.0;
  /// Robot tasks on the scenario clock, with holds filling every gap from t_begin to t_end.
  TaskSchedule schedule;
  MonitorSettings monitor;
  /// How the monitor tells people apart (`monitor.max_people`, `monitor.leave_distance`):
  /// max_people 1 for the one-person form, max(4, the people of `humans:`) for the list form.
  PeopleSettings people;
  double t_begin = 0.0;  ///< first camera frame
  double t_end = 0.0;    ///< last camera frame + prediction shift

  /// 1 + more_people.size().
  [[nodiscard]] std::size_t person_count() const noexcept { return 1 + more_people.size(); }
  /// Person i's clean motion (0: `human`).
  [[nodiscard]] const Recording& person_motion(std::size_t i) const { return i == 0 ? human : more_people.at(i - 1).human; }
  /// Person i's hierarchy (0: `human_hierarchy`).
  [[nodiscard]] const HierarchyMotion& person_hierarchy(std::size_t i) const {
    return i == 0 ? human_hierarchy : more_people.at(i - 1).hierarchy;
  }
};

/// The first of a simulated camera's noise keys ("noise_torso", "noise_limb", "noise_extremity")
/// whose sigma is not > 0, or nullptr. The joint estimator weighs each measurement by 1/sigma^2,
/// so a camera it is told has no noise is refused where it is read: a scenario's camera at that
/// key, a suite's variant at its noise_scale.
[[nodiscard]] const char* zero_noise_key(const TrackerModel& camera) noexcept;

/// Every frame of `human` at least 1 / rate_hz after the previous one kept (mocap → camera rate).
Recording at_camera_rate(const Recording& human, double rate_hz);

/// The joint estimator's cameras (MonitorSettings::estimator): one CameraNoise per camera id of
/// `cameras`, or of `tracker`, each with its simulator's σ per joint class (the tracker's noise
/// taken as calibrated); for clean frames `source_noise`, or the default σ. load_scenario() and place_human() call it.
void match_estimator_to_cameras(Scenario& scenario);

/// Moves the scenario's humans (their 18 points and their hierarchies) by T (applied on top of its
/// placement) and re-derives what the camera sees (re-simulating the tracker when there is one).
void place_human(Scenario& scenario, const Eigen::Isometry3d& T);

/// Reads and prepares a scenario. Throws InputError naming the file, line and field for anything
/// missing or malformed, and for errors in the files it refers to.
Scenario load_scenario(const std::filesystem::path& path);

}  // namespace sweepwatch
