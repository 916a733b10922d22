#pragma once
/// \file
/// The DDS topics of a live cell, named as ROS 2 names them on the wire: a ROS topic `/a/b` is
/// the DDS topic `rt/a/b`, a ROS type `pkg/msg/T` the DDS type `pkg::msg::dds_::T_` (the types'
/// IDL in idl/, the ROS 2 package in ros2/sweepwatch_msgs; README "Live cell", ROS 2 Humble).

namespace sweepwatch::ros2 {

/// sweepwatch_msgs/msg/SkeletonFrame, trackers to the monitor (ROS topic /sweepwatch/skeleton_frames).
inline constexpr const char* kSkeletonFramesTopic = "rt/sweepwatch/skeleton_frames";
/// sensor_msgs/msg/JointState, the robot controller to the monitor (ROS topic /joint_states).
inline constexpr const char* kJointStatesTopic = "rt/joint_states";
/// sweepwatch_msgs/msg/Verdict, the monitor to the robot (ROS topic /sweepwatch/verdict).
inline constexpr const char* kVerdictTopic = "rt/sweepwatch/verdict";
/// std_msgs/msg/Bool, true while the verdict is stop (ROS topic /sweepwatch/stop).
inline constexpr const char* kStopTopic = "rt/sweepwatch/stop";
/// std_msgs/msg/Float64, the commanded speed scale in [0, 1] (ROS topic /sweepwatch/speed_scale).
inline constexpr const char* kSpeedScaleTopic = "rt/sweepwatch/speed_scale";

}  // namespace sweepwatch::ros2
