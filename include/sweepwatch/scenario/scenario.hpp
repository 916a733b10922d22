#pragma once
/// \file
/// A scenario (YAML, format in README.md "Scenarios"): the human source and its placement in the
/// cell, the robot model, base pose and task schedule, and the monitor settings. Paths in the file
/// are relative to the file.

#include <filesystem>
#include <optional>
#include <string>

#include "sweepwatch/io/recording.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/sim/tracker_simulator.hpp"

namespace sweepwatch {

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path file;
  /// The human as recorded, placed in the cell, on the scenario clock (full rate; the ground
  /// truth's input).
  Recording human;
  /// What the monitor receives: `human` at the camera rate, or, when the scenario has a
  /// `human.tracker` section, what the simulated tracker reports.
  Recording camera;
  std::optional<TrackerModel> tracker;
  TrackerStats tracker_stats;
  double camera_rate_hz = 0.0;
  RobotModel robot;
  /// Added to every link radius when the robot's sweep is built (not in the ground truth): the
  /// cheap way to a safety margin, paid once offline instead of per human voxel.
  double robot_margin_m = 0.0;
  /// Robot tasks on the scenario clock, with holds filling every gap from t_begin to t_end.
  TaskSchedule schedule;
  MonitorSettings monitor;
  double t_begin = 0.0;  ///< first camera frame
  double t_end = 0.0;    ///< last camera frame + prediction shift
};

/// Every frame of `human` at least 1 / rate_hz after the previous one kept (mocap → camera rate).
Recording at_camera_rate(const Recording& human, double rate_hz);

/// Moves the scenario's human by T (applied on top of its placement) and re-derives what the
/// camera sees (re-simulating the tracker when there is one).
void place_human(Scenario& scenario, const Eigen::Isometry3d& T);

/// Reads and prepares a scenario. Throws InputError naming the file, line and field for anything
/// missing or malformed, and for errors in the files it refers to.
Scenario load_scenario(const std::filesystem::path& path);

}  // namespace sweepwatch
