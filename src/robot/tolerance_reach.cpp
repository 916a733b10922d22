#include "sweepwatch/robot/tolerance_reach.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

namespace sweepwatch {
namespace {

// The bound at one planned configuration, with `step_rad` the largest joint offset to the nearest
// sample over the plan's linear pieces on either side (0 at a sample).
double bound_at(const RobotModel& robot, const JointVector& q, double tolerance_rad, double step_rad) {
  RobotPose pose;
  forward_kinematics(robot, q, pose);
  std::array<Eigen::Vector3d, kRobotDof> origin{}, axis{};
  for (std::size_t k = 0; k < kRobotDof; ++k) {
    // Body k's frame is its joint's frame after the joint's rotation: its origin lies on the axis.
    origin[k] = pose.body[k].translation();
    axis[k] = (pose.body[k].linear() * robot.joints[k].axis).normalized();
  }
  double farthest = 0.0;
  std::array<double, kRobotDof> dist{};
  for (std::size_t link = 0; link < kRobotDof; ++link) {
    for (const Eigen::Vector3d& local : robot.link_paths[link]) {
      const Eigen::Vector3d p = pose.body[link] * local;
      for (std::size_t k = 0; k <= link; ++k) dist[k] = (p - origin[k]).cross(axis[k]).norm();
      double moved = 0.0, beyond = 0.0;
      for (std::size_t k = link + 1; k-- > 0;) {
        moved += dist[k] + step_rad * beyond;  // the distance at the plan, grown by the plan's step
        beyond += dist[k];
      }
      farthest = std::max(farthest, tolerance_rad * moved);
    }
  }
  return farthest;
}

}  // namespace

double tolerance_displacement_bound_m(const RobotModel& robot, const TaskSchedule& schedule, double tolerance_rad) {
  double farthest = 0.0;
  for (const RobotTask& task : schedule) {
    const std::vector<JointVector>& q = task.trajectory.q;
    for (std::size_t i = 0; i < q.size(); ++i) {
      // Half the step to either neighbour: every point of the two pieces is that near to a sample.
      double step = 0.0;
      if (i > 0) step = std::max(step, 0.5 * (q[i] - q[i - 1]).cwiseAbs().maxCoeff());
      if (i + 1 < q.size()) step = std::max(step, 0.5 * (q[i + 1] - q[i]).cwiseAbs().maxCoeff());
      farthest = std::max(farthest, bound_at(robot, q[i], tolerance_rad, step));
    }
  }
  return farthest;
}

}  // namespace sweepwatch
