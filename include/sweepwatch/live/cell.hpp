#pragma once
/// \file
/// A live cell file (YAML, format in README.md "Live cell"): what `watch` guards. The robot, its
/// base, margin and task schedule and the monitor settings are written as in a scenario (and read
/// by the same code); besides them the cameras (id, T_world_camera, expected rate), the input the
/// trackers and the robot controller send to, the verdict outputs, the sender allow-list, the
/// schedule's clock, the robot-state timeout and the live viewer. Paths are relative to the file.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sweepwatch/core/value_range.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/net/dds_network.hpp"
#include "sweepwatch/net/live_endpoint.hpp"
#include "sweepwatch/net/viewer_options.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/robot/schedule_tracker.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch {

/// A controller reports its joints at 125–500 Hz; 1 s without one is a lost controller.
inline constexpr ValueRange kRobotStateTimeoutRange{0.005, 1.0, "s"};
/// The schedule a cell's robot sweep covers (the sweep's memory grows with it).
inline constexpr ValueRange kCellScheduleRange{0.0, 3600.0, "s"};
inline constexpr std::size_t kMaxCellCameras = 16;
/// `frame_gather`: at most half the heartbeat period as well (checked when the cell is read).
inline constexpr ValueRange kFrameGatherRange{0.0, 0.02, "s"};

struct CellCamera {
  std::uint32_t id = 0;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  ///< frames arrive in the camera's frame
  double rate_hz = 30.0;
  /// Its tracker's position noise (`noise: {torso, limb, extremity}`, m at confidence 1): the
  /// joint estimator's measurement noise for this camera (monitor.prediction: estimator).
  CameraNoise noise{};
};

struct Cell {
  std::string name;
  std::string description;
  std::filesystem::path file;
  RobotModel robot;
  double robot_margin_m = 0.0;
  /// On the schedule clock, from 0 to schedule_end_s (holds fill every gap).
  TaskSchedule schedule;
  double schedule_end_s = 0.0;
  MonitorSettings monitor;
  /// How many people `watch` tells apart (`monitor.max_people`, `monitor.leave_distance`, as in a
  /// scenario; PeopleMonitor). Default 1: every skeleton is the one person's, as before issue 13.
  PeopleSettings people;
  /// Several people: how long `watch` waits, after the first skeleton of a camera frame (one
  /// camera, one stamp), for the others of that frame before it judges them together
  /// (`frame_gather`, s). A frame is judged at once when it holds as many skeletons as people are
  /// expected, or when a skeleton of another frame or a newer robot state arrives. Default 5 ms
  /// (at most half the heartbeat period).
  double frame_gather_s = 0.005;
  /// Several cameras are fused by the joint estimator (monitor.prediction: estimator, required
  /// then; the estimator knows camera id k as its entry k, so ids are below kMaxCellCameras).
  std::vector<CellCamera> cameras;
  /// Where skeleton frames and joint states arrive: a UDP address or a DDS domain.
  LiveEndpoint input{LiveTransport::Udp, UdpEndpoint{0x7F000001, 7400}};
  /// empty: any sender; UDP: the datagrams' source address, DDS: the addresses a participant announces
  std::vector<std::uint32_t> allowed_senders;
  /// Where each verdict goes (UDP addresses, and at most one DDS domain: the input's, when DDS).
  std::vector<LiveEndpoint> outputs;
  DdsNetwork dds;  ///< the network of the DDS endpoints
  /// The shared clock's time (s) of schedule time 0; unset: the first robot state's stamp is
  /// schedule time 0 (the robot starts its schedule when it starts reporting).
  std::optional<double> epoch_s;
  double robot_state_timeout_s = 0.1;
  /// How the robot's place on its schedule is found from its measured joints (`robot_place`).
  ScheduleTrackerSettings robot_place;
  /// The file line of `robot_place.tolerance`, or of `robot` when the tolerance is the default:
  /// where `watch` points when the margin does not cover the tolerance.
  std::size_t tolerance_line = 0;
  /// The fastest camera's period: the verdict is published at least this often (the heartbeat).
  double heartbeat_period_s = 1.0 / 30.0;
  /// The live web viewer `watch` serves (`viewer:`, its address 127.0.0.1 unless the file names
  /// another); none when the file has no `viewer` section.
  std::optional<viewer::ViewerOptions> viewer;

  /// The DDS domain of the input or an output; none when the cell uses UDP only.
  [[nodiscard]] std::optional<std::uint32_t> dds_domain() const noexcept;
  /// The camera with this id; nullptr when the cell has none.
  [[nodiscard]] const CellCamera* camera(std::uint32_t id) const noexcept;
};

/// Reads a cell file. Throws InputError naming the file, line and field for anything missing or
/// malformed (and for errors in the files it refers to).
Cell load_cell(const std::filesystem::path& path);

/// The cell as a scenario without people's sources: its name, robot, margin, schedule (time 0 to
/// schedule_end_s), monitor and people settings, at the fastest camera's rate. What the robot's sweep and
/// the viewer's scene are made from, as a replayed scenario's.
Scenario cell_as_scenario(const Cell& cell);

/// The robot's sweep over the cell's schedule (margin included, as a scenario's), through a
/// cache file when `cache` is not empty (loaded when it matches, written when absent).
SweptVolume sweep_cell_schedule(const Cell& cell, const std::filesystem::path& cache = {});

}  // namespace sweepwatch
