#include "sweepwatch/robot/robot_model.hpp"

#include <stdexcept>

namespace sweepwatch {
namespace {

Eigen::Isometry3d dh_fixed(double d, double a, double alpha) {
  return Eigen::Isometry3d(Eigen::Translation3d(0, 0, d) * Eigen::Translation3d(a, 0, 0) *
                           Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
}

std::vector<Eigen::Vector3d> dh_path(double d, double a) {
  std::vector<Eigen::Vector3d> path{Eigen::Vector3d::Zero()};
  if (d != 0.0) path.emplace_back(0, 0, d);
  if (a != 0.0) path.emplace_back(a, 0, d);
  return path;
}

}  // namespace

RobotModel robot_from_dh(std::string name, const DhParameters& dh, const std::array<double, kRobotDof>& radius) {
  RobotModel m;
  m.name = std::move(name);
  // Joint i rotates about z of frame i−1; its origin is the fixed part of the previous DH link,
  // with the joint's θ offset folded in (rotations about one axis commute).
  Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    m.joints[i].origin = previous * Eigen::AngleAxisd(dh.theta_offset[i], Eigen::Vector3d::UnitZ());
    m.joints[i].axis = Eigen::Vector3d::UnitZ();
    m.link_paths[i] = dh_path(dh.d[i], dh.a[i]);
    previous = dh_fixed(dh.d[i], dh.a[i], dh.alpha[i]);
  }
  m.tip = previous;
  m.link_radius_m = radius;
  return m;
}

namespace {
DhParameters universal_robots_dh(double d1, double a2, double a3, double d4, double d5, double d6) {
  DhParameters p;
  p.d = {d1, 0.0, 0.0, d4, d5, d6};
  p.a = {0.0, a2, a3, 0.0, 0.0, 0.0};
  p.alpha = {M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
  return p;
}

// The joints as Universal Robots' ROS 2 description (ur_description) and driver name them.
RobotModel universal_robot(std::string name, const DhParameters& dh, const std::array<double, kRobotDof>& radius) {
  RobotModel m = robot_from_dh(std::move(name), dh, radius);
  constexpr std::array<const char*, kRobotDof> kNames{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                      "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (std::size_t i = 0; i < kRobotDof; ++i) m.joints[i].name = kNames[i];
  return m;
}
}  // namespace

RobotModel ur5() {
  return universal_robot("ur5", universal_robots_dh(0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823),
                       {0.075, 0.060, 0.050, 0.045, 0.045, 0.045});
}

RobotModel ur5e() {
  RobotModel m = universal_robot("ur5e", universal_robots_dh(0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996),
                               {0.075, 0.060, 0.050, 0.045, 0.045, 0.045});
  m.joints[2].lower_rad = -M_PI;
  m.joints[2].upper_rad = M_PI;
  return m;
}

RobotModel ur10e() {
  return universal_robot("ur10e", universal_robots_dh(0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655),
                       {0.090, 0.075, 0.060, 0.050, 0.050, 0.050});
}

RobotModel builtin_robot(const std::string& name) {
  if (name == "ur5") return ur5();
  if (name == "ur5e") return ur5e();
  if (name == "ur10e") return ur10e();
  throw std::invalid_argument("unknown robot model '" + name + "' (built in: ur5, ur5e, ur10e; or a URDF file)");
}

namespace {
// Walks the chain from `T`; writes each body's pose when `bodies` is given; returns the flange.
Eigen::Isometry3d walk_chain(const RobotModel& m, Eigen::Isometry3d T, const JointVector& q,
                             std::array<Eigen::Isometry3d, kRobotDof>* bodies) noexcept {
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    T = T * m.joints[i].origin * Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], m.joints[i].axis);
    if (bodies != nullptr) (*bodies)[i] = T;
  }
  return T * m.tip;
}
}  // namespace

void forward_kinematics(const RobotModel& m, const JointVector& q, RobotPose& pose) noexcept {
  pose.flange = walk_chain(m, m.T_world_base, q, &pose.body);
}

Eigen::Isometry3d flange_in_base(const RobotModel& m, const JointVector& q) noexcept {
  return walk_chain(m, Eigen::Isometry3d::Identity(), q, nullptr);
}

}  // namespace sweepwatch
