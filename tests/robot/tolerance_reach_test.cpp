#include "sweepwatch/robot/tolerance_reach.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"

namespace sweepwatch {
namespace {

// The largest displacement of a link path's points (vertices and points between them) from the
// planned configuration q to q + d: forward kinematics, the brute-force oracle.
double displacement_m(const RobotModel& robot, const JointVector& q, const JointVector& d) {
  RobotPose planned, off;
  forward_kinematics(robot, q, planned);
  forward_kinematics(robot, q + d, off);
  double farthest = 0.0;
  for (std::size_t link = 0; link < kRobotDof; ++link) {
    const std::vector<Eigen::Vector3d>& path = robot.link_paths[link];
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Eigen::Vector3d& next = path[i + 1 < path.size() ? i + 1 : i];
      for (double s = 0.0; s <= 1.0; s += 0.25) {
        const Eigen::Vector3d p = (1.0 - s) * path[i] + s * next;
        farthest = std::max(farthest, (off.body[link] * p - planned.body[link] * p).norm());
      }
    }
  }
  return farthest;
}

// Every corner of the ±tolerance cube and as many random offsets inside it.
double worst_offset_m(const RobotModel& robot, const JointVector& q, double tolerance, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> inside(-tolerance, tolerance);
  double farthest = 0.0;
  for (unsigned corner = 0; corner < (1U << kRobotDof); ++corner) {
    JointVector d, r;
    for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(kRobotDof); ++j) {
      d[j] = (corner >> j & 1U) != 0 ? tolerance : -tolerance;
      r[j] = inside(rng);
    }
    farthest = std::max({farthest, displacement_m(robot, q, d), displacement_m(robot, q, r)});
  }
  return farthest;
}

TaskSchedule one_task(JointTrajectory trajectory) {
  RobotTask task;
  task.trajectory = std::move(trajectory);
  return {task};
}

// A planar arm: six joints about parallel z axes, each link 0.1·(i + 1) m along x, its path the
// straight line to the next joint. At q = 0 it lies stretched along x, so every joint's rotation
// moves a point the same way (+y) and the bound is tight to first order.
RobotModel planar_arm() {
  RobotModel arm;
  arm.name = "planar";
  double previous = 0.0;
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    arm.joints[i].origin = Eigen::Isometry3d(Eigen::Translation3d(previous, 0.0, 0.0));
    arm.joints[i].axis = Eigen::Vector3d::UnitZ();
    const double length = 0.1 * static_cast<double>(i + 1);
    arm.link_paths[i] = {Eigen::Vector3d::Zero(), Eigen::Vector3d(length, 0.0, 0.0)};
    arm.link_radius_m[i] = 0.01;
    previous = length;
  }
  return arm;
}

TEST(ToleranceReach, AStretchedPlanarArmGivesTheSumOfItsLeverArms) {
  const RobotModel arm = planar_arm();
  JointTrajectory still;
  still.t = {0.0};
  still.q = {JointVector::Zero()};
  const double tolerance = 0.01;
  // The arm's tip lies at 0.1 + 0.2 + … + 0.6 = 2.1 m; joint k's axis at x_k = 0.1·(1 + … + k).
  // Closed form: tolerance · Σ_k (2.1 − x_k) = 0.01 · (2.1 + 2.0 + 1.8 + 1.5 + 1.1 + 0.6) m.
  const double expected = tolerance * (2.1 + 2.0 + 1.8 + 1.5 + 1.1 + 0.6);
  EXPECT_NEAR(tolerance_displacement_bound_m(arm, one_task(still), tolerance), expected, 1e-12);
  // Every joint +tolerance: the tip moves by nearly that (chords, not arcs), so the bound is tight.
  const double moved = displacement_m(arm, JointVector::Zero(), JointVector::Constant(tolerance));
  EXPECT_LE(moved, expected);
  EXPECT_GT(moved, 0.99 * expected);
}

// Between two samples the plan passes configurations the samples do not hold: here the arm is
// folded at both samples and stretched half way. The bound covers the stretched arm too.
TEST(ToleranceReach, ThePlanBetweenItsSamplesIsCovered) {
  const RobotModel arm = planar_arm();
  JointTrajectory fold;
  fold.t = {0.0, 1.0};
  JointVector a, b;
  a << 0.0, 1.0, -1.0, 1.0, -1.0, 1.0;
  b = -a;
  fold.q = {a, b};
  const double tolerance = 0.01;
  const double bound = tolerance_displacement_bound_m(arm, one_task(fold), tolerance);
  std::mt19937_64 rng(15);
  double worst = 0.0;
  for (double s = 0.0; s <= 1.0; s += 0.05) worst = std::max(worst, worst_offset_m(arm, (1.0 - s) * a + s * b, tolerance, rng));
  EXPECT_LE(worst, bound);
  // The stretched middle moves farther than either folded end: without the growth over the plan's
  // step the samples' own bound would not hold it.
  const double at_ends = std::max(worst_offset_m(arm, a, tolerance, rng), worst_offset_m(arm, b, tolerance, rng));
  EXPECT_GT(worst, 1.1 * at_ends);
}

// The UR5 on the bundled cells' plan (Movement_No2, 6–12 s): at every 25th sample and half way to
// the next, the corners of the ±0.015 rad cube and random offsets inside it move no path point
// farther than the bound, and the bound is not loose by more than 2×.
TEST(ToleranceReach, BoundsEveryOffsetOfTheRecordedUr5Plan) {
  RobotModel ur = ur5();
  ur.T_world_base = Eigen::Translation3d(0.0, 0.0, 0.8) * Eigen::Isometry3d::Identity();
  const JointTrajectory log = read_joint_trajectory_csv(test::data_file("robot/ur5_recorded/Movement_No2/log_q_actual.csv"));
  JointTrajectory plan;
  for (std::size_t i = 0; i < log.t.size(); ++i) {
    const double t = log.t[i] - log.t.front();
    if (t >= 6.0 && t <= 12.0) {
      plan.t.push_back(t);
      plan.q.push_back(log.q[i]);
    }
  }
  ASSERT_GT(plan.q.size(), 300U);
  const double tolerance = 0.015;
  const double bound = tolerance_displacement_bound_m(ur, one_task(plan), tolerance);
  std::mt19937_64 rng(16);
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < plan.q.size(); i += 25) {
    worst = std::max(worst, worst_offset_m(ur, plan.q[i], tolerance, rng));
    worst = std::max(worst, worst_offset_m(ur, 0.5 * (plan.q[i] + plan.q[i + 1]), tolerance, rng));
  }
  RecordProperty("bound_m", std::to_string(bound));
  RecordProperty("sampled_m", std::to_string(worst));
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.5 * bound) << "bound " << bound << " m, sampled " << worst << " m";
  // Linear in the tolerance.
  EXPECT_NEAR(tolerance_displacement_bound_m(ur, one_task(plan), 2.0 * tolerance), 2.0 * bound, 1e-12);
  EXPECT_EQ(tolerance_displacement_bound_m(ur, {}, tolerance), 0.0);
}

}  // namespace
}  // namespace sweepwatch
