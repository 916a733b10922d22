#pragma once
/// \file
/// A simulated depth camera with a skeleton tracker (§3.1): turns clean motion into what a
/// tracker delivers — per-joint noise (extremities noisier than torso and legs, Fig. 3), random
/// dropouts, occlusion of joints hidden behind the robot's links or the person's own body as
/// seen from the camera, and wild points for joints at the edge of an occlusion (placed far from
/// the body). Seeded and deterministic. Several such cameras (issue 13) each see the scene from
/// their own pose at their own rate, phase and latency, and deliver asynchronously.

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "sweepwatch/io/recording.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {

struct TrackerModel {
  /// Camera position in the cell and the point it looks at (m, world).
  Eigen::Vector3d camera_position{2.5, 0.0, 1.6};
  Eigen::Vector3d look_at{0.0, 0.0, 1.0};
  double rate_hz = 27.0;  ///< the paper's 37 ms per frame
  /// Standard deviation of the per-axis position noise, m: neck and hips / shoulders, elbows,
  /// knees / wrists, ankles, nose, eyes, ears.
  double noise_torso_m = 0.008;
  double noise_limb_m = 0.012;
  double noise_extremity_m = 0.020;
  double dropout_probability = 0.01;  ///< per joint and frame, independent of occlusion
  /// A joint whose line of sight passes within this of an occluder (but clears it) is at the
  /// edge of an occlusion.
  double occlusion_edge_m = 0.03;
  double wild_probability = 0.3;  ///< chance that a joint at an occlusion edge is reported wild
  double wild_min_m = 0.3;        ///< wild points land this far ...
  double wild_max_m = 1.0;        ///< ... to this far from the true joint, along the line of sight
  bool occlusion = true;          ///< test lines of sight at all
  std::uint64_t seed = 1;
  /// Several cameras: the id the frames carry, the time of the first frame after the clean
  /// motion's start (the cameras' phases differ), and how long a frame takes to arrive.
  std::uint32_t camera_id = 0;
  double start_offset_s = 0.0;
  double latency_s = 0.0;
};

/// The camera's pose in the cell: at camera_position, its z axis towards look_at, its x axis
/// horizontal (the optical convention: x right, y down, z ahead). When look_at is straight above
/// or below, x is the world's x.
Eigen::Isometry3d T_world_camera(const TrackerModel& model);

/// What the simulator did, for reports.
struct TrackerStats {
  std::size_t frames = 0;
  std::size_t joints_occluded = 0;
  std::size_t joints_dropped = 0;
  std::size_t joints_wild = 0;
};

/// Samples `clean` (all joints observed, world frame, any rate) at the tracker's rate over its
/// time span and returns what the tracker reports, in the world frame. The robot follows
/// `schedule` (it occludes). Deterministic for a given seed.
Recording simulate_tracker(const Recording& clean, const RobotModel& robot, const TaskSchedule& schedule,
                           const TrackerModel& model, TrackerStats* stats = nullptr);

/// One frame as it reaches the monitor: captured at frame.timestamp by camera frame.camera_id,
/// arriving at arrival_s = timestamp + that camera's latency.
struct CameraDelivery {
  double arrival_s = 0.0;
  SkeletonFrame frame;
};

/// Every camera of `cameras` simulated as by simulate_tracker (each with its own model and seed),
/// their frames merged in order of arrival (ties: by camera id, then capture time). `stats`, when
/// given, receives one entry per camera. Throws std::invalid_argument as simulate_tracker does,
/// for no camera, for two cameras with one id, and for a negative or non-finite offset or latency.
std::vector<CameraDelivery> simulate_cameras(const Recording& clean, const RobotModel& robot, const TaskSchedule& schedule,
                                             std::span<const TrackerModel> cameras, std::vector<TrackerStats>* stats = nullptr);

/// Sorts deliveries into the order they reach the monitor: by arrival, then camera id, capture
/// time and track id (SkeletonFrame::person_id). Stable.
void order_by_arrival(std::vector<CameraDelivery>& deliveries);

/// The track id camera `camera_id` gives the `person`-th of `people` people: not the scenario's
/// index (a tracker does not know who is who), ids count down from the last person, 100 apart
/// per camera.
[[nodiscard]] std::uint32_t simulated_track_id(std::size_t person, std::size_t people, std::uint32_t camera_id) noexcept;

/// Person p's frames are simulated with every camera's seed + p × this (their noises differ).
inline constexpr std::uint64_t kPersonSeedStride = 7919;

/// Several people (issue 13) seen by the same cameras: each person's clean motion simulated by
/// every camera as simulate_cameras does (the seeds offset by kPersonSeedStride per person), each
/// frame carrying its camera's track id for that person (simulated_track_id), all merged by
/// order_by_arrival. People do not occlude one another (each is simulated alone with the robot).
/// `stats`, when given, receives one entry per camera, summed over the people. Throws as
/// simulate_cameras does, and for no person.
std::vector<CameraDelivery> simulate_cameras_for_people(std::span<const Recording> people, const RobotModel& robot,
                                                        const TaskSchedule& schedule, std::span<const TrackerModel> cameras,
                                                        std::vector<TrackerStats>* stats = nullptr);

}  // namespace sweepwatch
