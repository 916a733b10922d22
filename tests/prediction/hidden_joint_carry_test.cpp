#include "sweepwatch/prediction/hidden_joint_carry.hpp"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "test_support.hpp"

// The carry of hidden joints (prediction/hidden_joint_carry.hpp): expected positions are the
// parent's position in the new frame plus the offset observed before, worked out here.
namespace sweepwatch {
namespace {

constexpr double kGrid = 0.01;

// The CMU walk's first frame, every joint moved by d.
SkeletonFrame walk_pose(const Eigen::Vector3d& d = Eigen::Vector3d::Zero()) {
  SkeletonFrame f = test::cmu_walk().frames.front();
  for (JointState& j : f.joints)
    if (j.present()) j.position += d;
  return f;
}

// A robot sweep of one voxel at p (any time), with the checker prepared on it.
struct OneVoxelRobot {
  SweptVolume volume{kGrid};
  CollisionChecker checker{kGrid, CollisionOptions{}};
  explicit OneVoxelRobot(const Eigen::Vector3d& p) {
    volume.add(p, 0.0, 100.0, 1);
    checker.prepare(volume);
  }
};

// A robot far from everything (10 m away).
const CollisionChecker& far_robot() {
  static const OneVoxelRobot r(Eigen::Vector3d(10.0, 10.0, 10.0));
  return r.checker;
}

Eigen::Vector3d offset(const SkeletonFrame& f, Joint j, Joint from) { return f[j].position - f[from].position; }

void expect_carried(const SkeletonFrame& f, Joint j, const Eigen::Vector3d& expected) {
  EXPECT_TRUE(f[j].repaired()) << joint_name(j);
  EXPECT_EQ(f[j].mapped_to, j);
  EXPECT_EQ(f[j].confidence, 0.0F);
  EXPECT_LT((f[j].position - expected).norm(), 1e-12) << joint_name(j);
}

TEST(HiddenJointCarry, OnlySightedJointsAreRemembered) {
  // A wrist present in a later frame but not sighted there (an estimate propagated past its last
  // measurement) leaves its remembered offset, and its time, as they were at its last sighting.
  HiddenJointCarry carry(CarrySettings{});
  const SkeletonFrame seen = walk_pose();
  carry.remember(seen, 1.0);
  SkeletonFrame drifted = walk_pose();
  drifted.observe(Joint::RWrist, drifted[Joint::RWrist].position + Eigen::Vector3d(0.0, 0.15, 0.0));
  carry.remember(drifted, 1.1, HiddenJointCarry::kEveryJoint & ~(std::uint32_t{1} << index(Joint::RWrist)));
  SkeletonFrame now = walk_pose({0.1, 0.0, 0.0});
  now.clear(Joint::RWrist);
  now.clear(Joint::LWrist);
  EXPECT_EQ(carry.carry(now, 1.2, far_robot()), 2);
  expect_carried(now, Joint::RWrist, now[Joint::RElbow].position + offset(seen, Joint::RWrist, Joint::RElbow));
  expect_carried(now, Joint::LWrist, now[Joint::LElbow].position + offset(drifted, Joint::LWrist, Joint::LElbow));
  // Its time is the sighting's too: a hidden knee unsighted at 1.1 is past the carry time at 1.35.
  HiddenJointCarry knee_carry(CarrySettings{0.3, 0.0, false});
  knee_carry.remember(seen, 1.0);
  knee_carry.remember(drifted, 1.1, HiddenJointCarry::kEveryJoint & ~(std::uint32_t{1} << index(Joint::RKnee)));
  SkeletonFrame later = walk_pose();
  later.clear(Joint::RKnee);
  later.clear(Joint::LKnee);
  EXPECT_EQ(knee_carry.carry(later, 1.35, far_robot()), 1);
  EXPECT_TRUE(later[Joint::RKnee].missing());
  expect_carried(later, Joint::LKnee, later[Joint::LHip].position + offset(drifted, Joint::LKnee, Joint::LHip));
}

TEST(HiddenJointCarry, AHiddenChainKeepsItsOffsetsFromTheParentsInTheNewFrame) {
  HiddenJointCarry carry(CarrySettings{});
  const SkeletonFrame seen = walk_pose();
  carry.remember(seen, 1.0);
  // 0.2 s later the person has moved 10 cm; the right elbow and wrist are hidden.
  SkeletonFrame now = walk_pose({0.1, 0.0, 0.0});
  now.clear(Joint::RElbow);
  now.clear(Joint::RWrist);
  EXPECT_EQ(carry.carry(now, 1.2, far_robot()), 2);
  const Eigen::Vector3d elbow = now[Joint::RShoulder].position + offset(seen, Joint::RElbow, Joint::RShoulder);
  expect_carried(now, Joint::RElbow, elbow);
  expect_carried(now, Joint::RWrist, elbow + offset(seen, Joint::RWrist, Joint::RElbow));
  for (Joint j : kAllJoints) {
    if (j != Joint::RElbow && j != Joint::RWrist) {
      EXPECT_TRUE(now[j].observed()) << joint_name(j);
    }
  }
}

TEST(HiddenJointCarry, AfterTheCarryTimeAJointIsLeftToRepairButAHandStaysAHand) {
  CarrySettings s;
  s.hidden_s = 0.3;
  HiddenJointCarry carry(s);
  const SkeletonFrame seen = walk_pose();
  carry.remember(seen, 0.0);
  SkeletonFrame late = walk_pose();
  late.clear(Joint::LKnee);
  late.clear(Joint::LWrist);
  EXPECT_EQ(carry.carry(late, 0.301, far_robot()), 1);  // the knee: 301 ms > 300 ms
  EXPECT_TRUE(late[Joint::LKnee].missing());
  expect_carried(late, Joint::LWrist, late[Joint::LElbow].position + offset(seen, Joint::LWrist, Joint::LElbow));
  SkeletonFrame much_later = walk_pose();
  much_later.clear(Joint::LWrist);
  EXPECT_EQ(carry.carry(much_later, 60.0, far_robot()), 1);  // a hidden hand, a minute on
  // Without that rule a hand is a joint like any other.
  s.hands_while_hidden = false;
  HiddenJointCarry plain(s);
  plain.remember(seen, 0.0);
  SkeletonFrame hand = walk_pose();
  hand.clear(Joint::LWrist);
  EXPECT_EQ(plain.carry(hand, 0.301, far_robot()), 0);
  EXPECT_TRUE(hand[Joint::LWrist].missing());
  EXPECT_EQ(plain.carry(hand, 0.3, far_robot()), 1);  // exactly the carry time still carries
}

TEST(HiddenJointCarry, TheTrunkIsCarriedFromTheNeckOrFromTheHips) {
  HiddenJointCarry carry(CarrySettings{});
  const SkeletonFrame seen = walk_pose();
  carry.remember(seen, 0.0);
  SkeletonFrame no_hip = walk_pose({0.0, 0.05, 0.0});
  no_hip.clear(Joint::RHip);
  EXPECT_EQ(carry.carry(no_hip, 0.1, far_robot()), 1);
  expect_carried(no_hip, Joint::RHip, no_hip[Joint::Neck].position + offset(seen, Joint::RHip, Joint::Neck));
  SkeletonFrame no_neck = walk_pose({0.0, 0.05, 0.0});
  no_neck.clear(Joint::Neck);
  EXPECT_EQ(carry.carry(no_neck, 0.1, far_robot()), 1);
  const auto mid = [](const SkeletonFrame& f) { return Eigen::Vector3d(0.5 * (f[Joint::RHip].position + f[Joint::LHip].position)); };
  expect_carried(no_neck, Joint::Neck, mid(no_neck) + (seen[Joint::Neck].position - mid(seen)));
  // Neck and a hip both hidden: no anchor for the trunk, nothing else is carried either.
  SkeletonFrame headless = walk_pose();
  headless.clear(Joint::Neck);
  headless.clear(Joint::LHip);
  headless.clear(Joint::RWrist);
  EXPECT_EQ(carry.carry(headless, 0.1, far_robot()), 0);
  EXPECT_TRUE(headless[Joint::RWrist].missing());
}

TEST(HiddenJointCarry, AJointThatVanishedNearTheRobotIsCarriedForAsLongAsItStaysHidden) {
  CarrySettings s;
  s.hidden_s = 0.3;
  s.near_robot_m = 0.15;
  const SkeletonFrame seen = walk_pose();
  // One robot voxel 10 cm beside the right ankle (within 15 cm), on the side away from the left.
  const Eigen::Vector3d outward = (seen[Joint::RAnkle].position - seen[Joint::LAnkle].position).normalized();
  ASSERT_GT((seen[Joint::RAnkle].position - seen[Joint::LAnkle].position).norm(), 0.06);
  const OneVoxelRobot robot(seen[Joint::RAnkle].position + 0.10 * outward);
  HiddenJointCarry carry(s);
  carry.remember(seen, 0.0);
  SkeletonFrame later = walk_pose();
  later.clear(Joint::RAnkle);
  later.clear(Joint::LAnkle);
  EXPECT_EQ(carry.carry(later, 5.0, robot.checker), 1);
  expect_carried(later, Joint::RAnkle, later[Joint::RKnee].position + offset(seen, Joint::RAnkle, Joint::RKnee));
  EXPECT_TRUE(later[Joint::LAnkle].missing());
  // 0 turns the rule off: the right ankle is then left to repair like the left.
  s.near_robot_m = 0.0;
  HiddenJointCarry off(s);
  off.remember(seen, 0.0);
  SkeletonFrame again = walk_pose();
  again.clear(Joint::RAnkle);
  EXPECT_EQ(off.carry(again, 5.0, robot.checker), 0);
}

TEST(HiddenJointCarry, NothingIsCarriedThatWasNeverSeenOrWhenDisabled) {
  HiddenJointCarry carry(CarrySettings{});
  SkeletonFrame f = walk_pose();
  f.clear(Joint::RWrist);
  EXPECT_EQ(carry.carry(f, 1.0, far_robot()), 0);  // nothing remembered yet
  CarrySettings off;
  off.hidden_s = 0.0;
  HiddenJointCarry disabled(off);
  disabled.remember(walk_pose(), 0.0);
  EXPECT_EQ(disabled.carry(f, 0.01, far_robot()), 0);
  carry.remember(walk_pose(), 0.0);
  carry.reset();
  EXPECT_EQ(carry.carry(f, 0.01, far_robot()), 0);
}

TEST(HiddenJointCarry, RefusesNegativeOrNonFiniteSettings) {
  for (double bad : {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    CarrySettings s;
    s.hidden_s = bad;
    EXPECT_THROW(HiddenJointCarry{s}, std::invalid_argument);
    s = CarrySettings{};
    s.near_robot_m = bad;
    EXPECT_THROW(HiddenJointCarry{s}, std::invalid_argument);
  }
}

}  // namespace
}  // namespace sweepwatch
