#pragma once
// Private helper of the YAML files that describe a cell: the sections a scenario and a live cell
// file (live/cell.hpp) share, read by one code path so that both give the same errors (file, line,
// field) and the same settings for the same text.

#include <string>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "core/yaml_reader.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch::detail {

/// The head every such file starts with: `<version_key>: <version>` (InputError for another
/// version), an optional `name` (default: the file's stem) and `description`.
struct FileHeader {
  std::string name;
  std::string description;
};
FileHeader read_file_header(const YamlReader& y, const YAML::Node& root, const char* version_key, int version,
                            const std::string& file_stem);

/// parent[key] as {xyz: [x, y, z], yaw_deg: a}: a rotation about z, then the translation
/// (identity when absent).
Eigen::Isometry3d read_placement(const YamlReader& y, const YAML::Node& parent, const char* key, const std::string& path);

/// `noise: {torso, limb, extremity}` at `node` (m per axis at confidence 1; absent keys keep
/// `noise`'s): a sensor's position noise as the joint estimator is told it (a cell's camera, a
/// scenario's unsimulated source).
CameraNoise read_camera_noise(const YamlReader& y, const YAML::Node& node, const std::string& path, CameraNoise noise);

/// `node` (at `field`) as a prediction mode's name (prediction_mode_from_name); InputError naming
/// the modes otherwise.
PredictionMode read_prediction_mode(const YamlReader& y, const YAML::Node& node, const std::string& field);

/// `node` (at `field`) as a motion model's name (motion_model_from_name); InputError naming the
/// models otherwise.
MotionModel read_motion_model(const YamlReader& y, const YAML::Node& node, const std::string& field);

/// `whole-frame` or `per-joint` at `node` (InputError naming file, line and `field` otherwise).
PlausibilityRule read_plausibility_rule(const YamlReader& y, const YAML::Node& node, const std::string& field);

/// `monitor:` (absent: the defaults) into `m`: grid, prediction, carry, stale timeout, reaction,
/// collision options, caps, body profile, plausibility rule. An estimator_model without
/// prediction: estimator is refused at its line (nothing would read it).
void read_monitor_section(const YamlReader& y, const YAML::Node& root, MonitorSettings& m);

/// `monitor.max_people` (a whole number in kMaxPeopleRange) and `monitor.leave_distance` (m) into
/// `people`; absent keys keep what `people` holds (the file kind's default).
void read_people_section(const YamlReader& y, const YAML::Node& root, PeopleSettings& people);

/// The camera rate's part of the settings: the reaction's camera period, and the stale timeout
/// (three periods unless `monitor.stale_timeout` gives it; at most kMaxStaleTimeoutPeriods).
void apply_camera_rate(const YamlReader& y, const YAML::Node& root, double camera_rate_hz, MonitorSettings& m);

struct RobotSection {
  RobotModel model;
  double margin_m = 0.0;
  TaskSchedule schedule;  ///< the tasks, with holds filling every gap from t_begin to t_end
};

/// `robot:` (required): model or URDF, base, margin, stopping (into m.reaction), tasks; tasks
/// without a start time follow the previous one, the first starts at `t_begin`.
RobotSection read_robot_section(const YamlReader& y, const YAML::Node& root, double t_begin, double t_end, MonitorSettings& m);

}  // namespace sweepwatch::detail
