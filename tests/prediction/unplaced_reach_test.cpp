#include "sweepwatch/prediction/unplaced_reach.hpp"

#include <gtest/gtest.h>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/skeleton/repair.hpp"

namespace sweepwatch {
namespace {

// Every joint observed, arms hanging, legs straight (metres, any frame).
SkeletonFrame standing() {
  struct Place {
    Joint joint;
    double x, y, z;
  };
  static constexpr Place kPlaces[] = {
      {Joint::Nose, 0.0, 0.1, 1.7},      {Joint::Neck, 0.0, 0.0, 1.5},      {Joint::RShoulder, -0.18, 0.0, 1.5},
      {Joint::LShoulder, 0.18, 0.0, 1.5}, {Joint::RElbow, -0.2, 0.0, 1.21},  {Joint::LElbow, 0.2, 0.0, 1.21},
      {Joint::RWrist, -0.2, 0.0, 0.96},  {Joint::LWrist, 0.2, 0.0, 0.96},   {Joint::RHip, -0.1, 0.0, 1.04},
      {Joint::LHip, 0.1, 0.0, 1.04},     {Joint::RKnee, -0.1, 0.0, 0.62},   {Joint::LKnee, 0.1, 0.0, 0.62},
      {Joint::RAnkle, -0.1, 0.0, 0.21},  {Joint::LAnkle, 0.1, 0.0, 0.21},   {Joint::REye, 0.0, 0.1, 1.72},
      {Joint::LEye, 0.0, 0.1, 1.72},     {Joint::REar, 0.0, 0.1, 1.72},     {Joint::LEar, 0.0, 0.1, 1.72}};
  SkeletonFrame f;
  for (const Place& p : kPlaces) f.observe(p.joint, Eigen::Vector3d(p.x, p.y, p.z));
  return f;
}

SkeletonFrame repaired_without(std::initializer_list<Joint> hidden) {
  SkeletonFrame f = standing();
  for (Joint j : hidden) f.clear(j);
  EXPECT_TRUE(repair(f, default_adult_profile()).ok());
  return f;
}

// Oracle: the default profile's documented lengths (body_profile.hpp): upper arm 0.29, forearm
// 0.25, thigh 0.42, shin 0.41 m; hand 0.08 m long and 0.05 m half-wide; foot 0.06 m half-wide.
TEST(UnplacedReach, AWristRepairedOntoItsElbowReachesForearmAndHandAroundIt) {
  const UnplacedReach r = unplaced_reach(repaired_without({Joint::RWrist}), default_adult_profile(), ReachRule::Arms);
  ASSERT_EQ(r.count, 1);
  EXPECT_EQ(r.limbs[0].end, Joint::RWrist);
  EXPECT_EQ(r.limbs[0].anchor, Joint::RElbow);
  EXPECT_NEAR(r.limbs[0].radius_m, 0.25 + 0.08 + 0.05, 1e-12);
  EXPECT_EQ(r.joints, 1U << index(Joint::RWrist));
}

TEST(UnplacedReach, AWristAndElbowRepairedOntoTheShoulderReachTheWholeArmAroundIt) {
  const UnplacedReach r = unplaced_reach(repaired_without({Joint::LWrist, Joint::LElbow}), default_adult_profile(), ReachRule::Arms);
  ASSERT_EQ(r.count, 1);
  EXPECT_EQ(r.limbs[0].anchor, Joint::LShoulder);
  EXPECT_NEAR(r.limbs[0].radius_m, 0.29 + 0.25 + 0.08 + 0.05, 1e-12);
  EXPECT_EQ(r.joints, (1U << index(Joint::LWrist)) | (1U << index(Joint::LElbow)));
}

TEST(UnplacedReach, LegsOnlyUnderTheLimbsRule) {
  const SkeletonFrame f = repaired_without({Joint::RAnkle, Joint::LAnkle, Joint::LKnee});
  EXPECT_EQ(unplaced_reach(f, default_adult_profile(), ReachRule::Arms).count, 0);
  const UnplacedReach r = unplaced_reach(f, default_adult_profile(), ReachRule::Limbs);
  ASSERT_EQ(r.count, 2);
  EXPECT_EQ(r.limbs[0].anchor, Joint::RKnee);
  EXPECT_NEAR(r.limbs[0].radius_m, 0.41 + 0.06, 1e-12);
  EXPECT_EQ(r.limbs[1].anchor, Joint::LHip);
  EXPECT_NEAR(r.limbs[1].radius_m, 0.42 + 0.41 + 0.06, 1e-12);
}

// A carried wrist (mapped onto itself, HiddenJointCarry) is placed; so is every joint under Off.
TEST(UnplacedReach, ACarriedWristIsPlacedAndOffGivesNoReach) {
  SkeletonFrame carried = standing();
  carried[Joint::RWrist].status = JointStatus::Repaired;
  carried[Joint::RWrist].mapped_to = Joint::RWrist;
  EXPECT_EQ(unplaced_reach(carried, default_adult_profile(), ReachRule::Limbs).count, 0);
  EXPECT_EQ(unplaced_reach(repaired_without({Joint::RWrist}), default_adult_profile(), ReachRule::Off).count, 0);
}

// The balls sit on the anchor where each pose has it, labelled as the curves' hand.
TEST(UnplacedReach, TheWindowsBallMovesWithItsAnchor) {
  const SkeletonFrame from = repaired_without({Joint::RWrist});
  SkeletonFrame to = from;
  for (JointState& s : to.joints) s.position += Eigen::Vector3d(0.3, 0.0, 0.0);
  const ReachBalls b = reach_balls(unplaced_reach(from, default_adult_profile(), ReachRule::Arms), from, to);
  ASSERT_EQ(b.count, 1);
  EXPECT_TRUE(b.balls[0].c0.isApprox(Eigen::Vector3d(-0.2, 0.0, 1.21)));
  EXPECT_TRUE(b.balls[0].c1.isApprox(Eigen::Vector3d(0.1, 0.0, 1.21)));
  EXPECT_EQ(label_body_part(b.balls[0].label), BodyPart::RHand);
}

}  // namespace
}  // namespace sweepwatch
