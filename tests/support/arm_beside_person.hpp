#pragma once
// A standing person and a UR5 beside them whose arm reaches into them or away from them by its
// base joint alone: the scene of the closed-loop tests (a robot behind its plan is found where it
// is). The ground truth's capsules (sim/ground_truth.hpp) say how far apart they are.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/sim/ground_truth.hpp"
#include "test_support.hpp"

namespace sweepwatch::test {

/// The walk's first pose, standing still; the UR5's base 0.75 m beside the neck and 0.35 m below
/// it; `into` and `away` the base-joint angles (every 10°) deepest inside the person and farthest
/// from them.
struct ArmBesidePerson {
  SkeletonFrame person = cmu_walk().frames.front();
  RobotModel ur = ur5();
  JointVector into = JointVector::Zero();
  JointVector away = JointVector::Zero();

  ArmBesidePerson() {
    const Eigen::Vector3d neck = person[Joint::Neck].position;
    ur.T_world_base = Eigen::Translation3d(neck.x(), neck.y() - 0.75, neck.z() - 0.35) * Eigen::Isometry3d::Identity();
    double deepest = 1e9, farthest = -1e9;
    for (int a = 0; a < 36; ++a) {
      JointVector q = JointVector::Zero();
      q[0] = a * M_PI / 18.0;
      const double d = distance(q);
      if (d < deepest) deepest = d, into = q;
      if (d > farthest) farthest = d, away = q;
    }
    EXPECT_LT(deepest, -0.05) << "the arm must reach into the person";
    EXPECT_GT(farthest, 0.2) << "and away from them";
  }
  /// Ground truth: the person's capsules against the robot's at q (m, negative inside).
  [[nodiscard]] double distance(const JointVector& q) const {
    RobotPose pose;
    forward_kinematics(ur, q, pose);
    std::array<Eigen::Vector3d, kJointCount> p;
    for (Joint j : kAllJoints) p[index(j)] = person[j].position;
    return human_robot_distance(p, ur, pose, HumanCapsuleRadii{});
  }
  /// The person at time t.
  [[nodiscard]] SkeletonFrame at(double t) const {
    SkeletonFrame f = person;
    f.timestamp = t;
    return f;
  }
};

}  // namespace sweepwatch::test
