#pragma once
/// \file
/// A 6-axis serial arm: a chain of revolute joints, each a fixed origin followed by a rotation
/// about its axis (the URDF form; standard DH parameters are converted to it), a tool transform,
/// the base pose in the cell, and a radius per link for its capsules (robot_sweep.hpp).

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sweepwatch {

inline constexpr std::size_t kRobotDof = 6;
using JointVector = Eigen::Matrix<double, kRobotDof, 1>;  ///< joint angles, radians

/// Standard Denavit–Hartenberg parameters: T_i−1,i = Rz(θ_i + θ0_i) · Tz(d_i) · Tx(a_i) · Rx(α_i).
struct DhParameters {
  std::array<double, kRobotDof> d{};      ///< metres
  std::array<double, kRobotDof> a{};      ///< metres
  std::array<double, kRobotDof> alpha{};  ///< radians
  std::array<double, kRobotDof> theta_offset{};
};

/// One revolute joint of the chain, in its parent body's frame.
struct ChainJoint {
  std::string name;  ///< as the controller names it (a JointState's `name`)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< fixed transform parent body → joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            ///< unit rotation axis in the joint frame
  double lower_rad = -2.0 * M_PI;
  double upper_rad = 2.0 * M_PI;
};

/// The robot: kinematics, geometry for the sweep, placement in the cell.
struct RobotModel {
  std::string name;
  std::array<ChainJoint, kRobotDof> joints{};
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  ///< last body → flange (TCP without tool)
  /// Geometry of body i (the body moved by joint i) as a polyline in its own frame, metres: the
  /// straight path to the next joint's origin (or the flange). Zero-length pieces are dropped.
  std::array<std::vector<Eigen::Vector3d>, kRobotDof> link_paths{};
  std::array<double, kRobotDof> link_radius_m{};  ///< radius of the capsules around each body's path
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
};

/// A model from standard DH parameters. Link paths follow the DH offsets (d along z, then a
/// along x), so each body's capsules run where the real link is, to within its radius.
RobotModel robot_from_dh(std::string name, const DhParameters& dh, const std::array<double, kRobotDof>& link_radius_m);

/// Built-in models with Universal Robots' published DH parameters (data/README.md), the joint
/// names of Universal Robots' ROS 2 description (shoulder_pan_joint, shoulder_lift_joint,
/// elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint) and link radii (m): UR5 0.075, 0.060, 0.050, 0.045, 0.045, 0.045; UR5e the same; UR10e 0.090,
/// 0.075, 0.060, 0.050, 0.050, 0.050 — each the radius of the link's housing, rounded up.
RobotModel ur5();
RobotModel ur5e();
RobotModel ur10e();

/// "ur5", "ur5e" or "ur10e"; throws std::invalid_argument naming the known models otherwise.
RobotModel builtin_robot(const std::string& name);

/// Reads a URDF file (urdfdom): the chain of the six revolute (or continuous) joints from
/// `base_link` to `tip_link`, with joint limits; each link's radius from its collision cylinder
/// or sphere when it has one, else `default_radius_m`. Throws InputError naming the file and the
/// link or joint on a malformed file, a chain that is not six revolute joints, or absent links.
RobotModel load_urdf_robot(const std::filesystem::path& path, const std::string& base_link, const std::string& tip_link,
                           double default_radius_m = 0.05);

/// World poses of the six bodies (frame of body i after joint i's rotation) and of the flange.
struct RobotPose {
  std::array<Eigen::Isometry3d, kRobotDof> body{};
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
};

/// Forward kinematics in the world frame. Allocation-free.
void forward_kinematics(const RobotModel& model, const JointVector& q, RobotPose& pose) noexcept;

/// Flange pose in the robot's base frame (what a UR controller logs as its TCP with no tool).
Eigen::Isometry3d flange_in_base(const RobotModel& model, const JointVector& q) noexcept;

}  // namespace sweepwatch
