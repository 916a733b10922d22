#include "sweepwatch/collision/collision_check.hpp"

#include <random>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/sweep/sweep.hpp"
#include "brute_force_check.hpp"
#include "robot_oracle.hpp"
#include "sequenced_draws.hpp"

namespace sweepwatch {
namespace {

using test::brute_force;

void random_fill(SweptVolume& v, std::mt19937& rng, int voxels, int extent, double t_from = 0.0, double t_to = 10.0,
                 double max_len = 1.5, int origin = 0) {
  std::uniform_int_distribution<int> c(origin, origin + extent - 1);
  std::uniform_real_distribution<double> t(t_from, t_to);
  std::uniform_real_distribution<double> len(0.0, max_len);
  std::uniform_int_distribution<std::uint32_t> label(0, 50);
  for (int n = 0; n < voxels; ++n) {
    const double t0 = t(rng);
    const Eigen::Vector3i voxel = test::draw3(c, rng);
    const double length = len(rng);
    v.add_interval(pack_voxel(voxel.x(), voxel.y(), voxel.z()), {t0, t0 + length, label(rng)});
  }
}

// Short human windows against a long robot schedule: the time slabs and the bounding-box early-out
// decide most checks; they must never change an answer.
TEST(CollisionCheck, TimeSlabsAgreeWithBruteForceOnShortWindows) {
  std::mt19937 rng(99);
  const double h = 0.01;
  std::size_t collisions = 0, trials = 0;
  for (const CollisionOptions o : {CollisionOptions{0.0, 0.0}, CollisionOptions{0.02, 0.05}}) {
    SweptVolume robot(h);
    random_fill(robot, rng, 3000, 30, 0.0, 20.0, 0.2);
    CollisionChecker prepared(h, o);
    prepared.prepare(robot);
    std::uniform_real_distribution<double> window(-1.0, 21.0);
    std::uniform_int_distribution<int> place(-10, 30);
    for (int trial = 0; trial < 300; ++trial, ++trials) {
      SweptVolume human(h);
      const double w = window(rng);
      random_fill(human, rng, 80, 6, w, w + 0.1, 0.05, place(rng));
      const CollisionResult want = brute_force(human, robot, o);
      CollisionResult got;
      ASSERT_EQ(prepared.check(human, robot, got), CheckStatus::Ok);
      ASSERT_EQ(got.collision, want.collision) << "trial " << trial;
      ASSERT_EQ(got.colliding_voxels, want.colliding_voxels);
      if (!want.collision) continue;
      ++collisions;
      ASSERT_EQ(got.time, want.time);
      ASSERT_EQ(got.human_voxel, want.human_voxel);
    }
  }
  EXPECT_GT(collisions, trials / 20);  // both answers occur
  EXPECT_LT(collisions, trials * 9 / 10);
}

TEST(CollisionCheck, AgreesWithBruteForceOnRandomClouds) {
  std::mt19937 rng(2024);
  const double h = 0.01;
  for (const CollisionOptions o : {CollisionOptions{0.0, 0.0}, CollisionOptions{0.015, 0.0}, CollisionOptions{0.0, 0.3},
                                   CollisionOptions{0.025, 0.2}}) {
    const CollisionChecker checker(h, o);
    for (int trial = 0; trial < 30; ++trial) {
      SweptVolume human(h), robot(h);
      random_fill(human, rng, 150, 8);
      random_fill(robot, rng, 150, 8);
      CollisionResult got;
      std::vector<VoxelKey> listed;
      listed.reserve(human.voxel_count());
      ASSERT_EQ(checker.check(human, robot, got, &listed), CheckStatus::Ok);
      const CollisionResult want = brute_force(human, robot, o);
      ASSERT_EQ(got.collision, want.collision);
      ASSERT_EQ(got.colliding_voxels, want.colliding_voxels);
      ASSERT_EQ(listed.size(), want.colliding_voxels);
      if (!want.collision) continue;
      ASSERT_EQ(got.time, want.time);
      ASSERT_EQ(got.human_voxel, want.human_voxel);
      ASSERT_EQ(got.human_label, want.human_label);
      ASSERT_EQ(got.robot_label, want.robot_label);
      ASSERT_TRUE(got.location.isApprox(voxel_center(want.human_voxel, h)));
      // A list without room for all of them holds what fits, and the count stays whole.
      std::vector<VoxelKey> short_list;
      short_list.reserve(1);
      CollisionResult counted;
      ASSERT_EQ(checker.check(human, robot, counted, &short_list), CheckStatus::Ok);
      ASSERT_EQ(short_list.size(), 1U);
      ASSERT_EQ(short_list.capacity(), 1U);
      ASSERT_EQ(counted.colliding_voxels, want.colliding_voxels);
      // The same answer through the robot's bit mask.
      CollisionChecker prepared(h, o);
      prepared.prepare(robot);
      CollisionResult masked;
      ASSERT_EQ(prepared.check(human, robot, masked), CheckStatus::Ok);
      ASSERT_EQ(masked.colliding_voxels, want.colliding_voxels);
      ASSERT_EQ(masked.time, want.time);
      ASSERT_EQ(masked.human_voxel, want.human_voxel);
    }
  }
}

TEST(CollisionCheck, SamePlaceDifferentTimesIsNoCollision) {
  SweptVolume human(0.01), robot(0.01);
  for (int i = 0; i < 20; ++i) {
    human.add_interval(pack_voxel(i, 0, 0), {1.0, 2.0, 0});
    robot.add_interval(pack_voxel(i, 0, 0), {2.5, 4.0, 1});
  }
  CollisionResult r;
  ASSERT_EQ(CollisionChecker(0.01, {}).check(human, robot, r), CheckStatus::Ok);
  EXPECT_FALSE(r.collision);
  // A time tolerance larger than the gap makes them overlap.
  ASSERT_EQ(CollisionChecker(0.01, {0.0, 0.6}).check(human, robot, r), CheckStatus::Ok);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.colliding_voxels, 20U);
}

TEST(CollisionCheck, EmptyCloudsAndGridMismatch) {
  SweptVolume a(0.01), b(0.01), c(0.02);
  CollisionResult r;
  const CollisionChecker checker(0.01, {});
  EXPECT_EQ(checker.check(a, b, r), CheckStatus::Ok);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(checker.check(a, c, r), CheckStatus::GridMismatch);
  EXPECT_THROW(CollisionChecker(0.01, {-1.0, 0.0}), std::invalid_argument);
}

TEST(CollisionCheck, HandSweptThroughAStillLinkHitsAtTheRightTimeAndLink) {
  // A UR5 holding still; a 6 cm "hand" square moves at 0.5 m/s along x straight through the
  // middle of link 3 (the forearm). First contact: when the hand's leading face reaches the
  // forearm tube.
  const double h = 0.01;
  RobotModel ur = ur5();
  const JointVector q = (JointVector() << 0.0, -M_PI / 2, M_PI / 2, 0.0, 0.0, 0.0).finished();
  RobotPose pose;
  forward_kinematics(ur, q, pose);
  // Forearm (body 2) path: from body 2's origin along its x axis by a3.
  const Eigen::Vector3d a = pose.body[2] * Eigen::Vector3d::Zero();
  const Eigen::Vector3d b = pose.body[2] * Eigen::Vector3d(ur.link_paths[2].back());
  const Eigen::Vector3d mid = 0.5 * (a + b);
  const Eigen::Vector3d axis = (b - a).normalized();
  // Motion direction perpendicular to the forearm.
  const Eigen::Vector3d dir = axis.cross(Eigen::Vector3d::UnitZ()).norm() > 0.1 ? axis.cross(Eigen::Vector3d::UnitZ()).normalized()
                                                                                  : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d side = axis;  // the square spans the forearm's direction and z
  const double speed = 0.5, start = 0.4, half = 0.03;
  auto hand_at = [&](double dist) {
    const Eigen::Vector3d c = mid - dir * dist;
    CurveSet s;
    s.points = {c - half * side - half * Eigen::Vector3d::UnitZ(), c + half * side - half * Eigen::Vector3d::UnitZ(),
                c + half * side + half * Eigen::Vector3d::UnitZ(), c - half * side + half * Eigen::Vector3d::UnitZ()};
    s.labels = {7, 7, 7, 7};
    s.curves = {{0, 4, true}};
    return s;
  };
  const double t0 = 100.0;
  const double t1 = t0 + 2.0 * start / speed;
  SweptVolume human(h);
  const CurveSet poses[2] = {hand_at(start), hand_at(-start)};
  const double times[2] = {t0, t1};
  ASSERT_EQ(sweep_sequence(poses, times, {.interior = false}, human), SweepStatus::Ok);

  RobotTask still;
  still.trajectory.t = {0.0, 1.0, 2.0};
  still.trajectory.q = {q, q, q};
  still.start_time_s = t0 - 0.5;
  SweptVolume robot(h);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur), still, {}, robot), SweepStatus::Ok);

  CollisionResult r;
  ASSERT_EQ(CollisionChecker(h, {}).check(human, robot, r), CheckStatus::Ok);
  ASSERT_TRUE(r.collision);
  EXPECT_EQ(robot_label(2), r.robot_label);
  EXPECT_EQ(r.human_label, 7U);
  const double contact = t0 + (start - ur.link_radius_m[2]) / speed;  // hand plane meets the tube
  EXPECT_NEAR(r.time, contact, 2.0 * h / speed);
  EXPECT_LT((r.location - mid).norm(), ur.link_radius_m[2] + half + 2 * h);
}


// A small closed curve (a "hand": a square of half-side `half` spanning d1 and d2) around c.
CurveSet square_around(const Eigen::Vector3d& c, const Eigen::Vector3d& d1, const Eigen::Vector3d& d2, double half1, double half2,
                       std::uint32_t label) {
  CurveSet s;
  s.points = {c - half1 * d1 - half2 * d2, c + half1 * d1 - half2 * d2, c + half1 * d1 + half2 * d2, c - half1 * d1 + half2 * d2};
  s.labels = {label, label, label, label};
  s.curves = {{0, 4, true}};
  return s;
}

TEST(CollisionCheck, AHandInsideAMovingLinkOnItsFirstFrameIsAContact) {
  // The real UR5 task, margin grown in: a 3 cm hand appears on the forearm's axis (link 3),
  // wholly inside its margin, and is swept over one camera period with its caps. It crosses no
  // surface of the robot; it is inside the link's volume, so it is a contact from its first
  // instant, and the robot's bit mask holds it (the carry's robot_within).
  const double h = 0.01;
  const RobotModel ur = test::margin_grown_ur5();
  const RobotTask task = test::movement_no1(0.0, 6.0);
  SweptVolume robot(h, 0.1);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur), task, {}, robot), SweepStatus::Ok);
  CollisionChecker checker(h, {});
  checker.prepare(robot);
  int contacts = 0;
  for (const double t0 : {1.0, 2.5, 4.0, 5.5}) {
    RobotPose pose;
    forward_kinematics(ur, task.trajectory.at(task.trajectory.start() + t0), pose);
    const Eigen::Vector3d a = pose.body[2] * ur.link_paths[2].front();
    const Eigen::Vector3d b = pose.body[2] * ur.link_paths[2].back();
    const Eigen::Vector3d mid = 0.5 * (a + b);
    const Eigen::Vector3d axis = (b - a).normalized();
    const Eigen::Vector3d side = axis.unitOrthogonal();
    const CurveSet poses[2] = {square_around(mid, axis, side, 0.015, 0.015, 7),
                               square_around(mid + 0.003 * side, axis, side, 0.015, 0.015, 7)};
    const double times[2] = {t0, t0 + 0.033};
    SweptVolume hand(h);
    ASSERT_EQ(sweep_sequence(poses, times, {}, hand), SweepStatus::Ok);
    EXPECT_TRUE(checker.robot_within(mid, 0.0)) << "t0 " << t0;
    CollisionResult r;
    ASSERT_EQ(checker.check(hand, robot, r), CheckStatus::Ok);
    ASSERT_TRUE(r.collision) << "t0 " << t0;
    EXPECT_EQ(r.time, t0);  // at once: the robot was there before the hand came
    // (The robot label names what held the voxel first: link 2 may have passed there before
    // link 3, in the same interval.)
    EXPECT_EQ(r.human_label, 7U);
    ++contacts;
  }
  EXPECT_EQ(contacts, 4);
}

TEST(CollisionCheck, AForearmLyingAlongALinkIsAContact) {
  // A forearm, 16 cm by 5 cm, lying flat 4 cm from the axis of the UR5's held upper arm (link 2,
  // 11 cm radius with the margin), clear of the shoulder's and the elbow's capsules: inside the
  // link's volume, so a contact; the same forearm 3 cm outside the margin is none.
  const double h = 0.01;
  const RobotModel ur = test::margin_grown_ur5();
  const JointVector q = (JointVector() << 0.3, -1.2, 1.4, -0.5, 1.0, 0.0).finished();
  RobotTask held;
  held.trajectory.t = {0.0, 2.0};
  held.trajectory.q = {q, q};
  held.start_time_s = 20.0;
  SweptVolume robot(h, 0.1);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur), held, {}, robot), SweepStatus::Ok);
  RobotPose pose;
  forward_kinematics(ur, q, pose);
  const Eigen::Vector3d a = pose.body[1] * ur.link_paths[1].front();
  const Eigen::Vector3d b = pose.body[1] * ur.link_paths[1].back();
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d out = axis.unitOrthogonal();
  const Eigen::Vector3d across = axis.cross(out);
  CollisionChecker checker(h, {});
  checker.prepare(robot);
  const auto forearm_at = [&](double from_axis) {
    const Eigen::Vector3d c = a + 0.225 * axis + from_axis * out;
    const CurveSet poses[2] = {square_around(c, axis, across, 0.08, 0.025, 3), square_around(c + 0.002 * axis, axis, across, 0.08, 0.025, 3)};
    const double times[2] = {21.0, 21.033};
    SweptVolume arm(h);
    EXPECT_EQ(sweep_sequence(poses, times, {}, arm), SweepStatus::Ok);
    CollisionResult r;
    EXPECT_EQ(checker.check(arm, robot, r), CheckStatus::Ok);
    return r;
  };
  const CollisionResult inside = forearm_at(0.04);
  ASSERT_TRUE(inside.collision);
  EXPECT_EQ(inside.time, 21.0);
  EXPECT_EQ(inside.robot_label, robot_label(1));
  EXPECT_GT(inside.colliding_voxels, 60U);  // the whole forearm, not an edge of it
  EXPECT_FALSE(forearm_at(ur.link_radius_m[1] + 0.03).collision);
}

}  // namespace
}  // namespace sweepwatch
