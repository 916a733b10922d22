#include "sweepwatch/sim/ground_truth.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sweepwatch/io/bvh.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A person in metres (bvh11 naming), standing upright, the right arm held straight out to their
// right (BVH −x) at shoulder height, a hand that ends in one long finger; only the root moves, by
// its Xposition: 1.5 m at t = 0 to 0.9 m at t = 1 s (BVH x is world x). Points along the right arm
// from the root: shoulder (−0.18, 0.45), elbow −0.28, wrist −0.25, knuckles −0.08, fingertip
// −0.10 further in x; the tip is 0.89 m to the root's −x, 1.45 m above the floor (root 1.0 m up).
constexpr double kTipFromRoot_m = 0.18 + 0.28 + 0.25 + 0.08 + 0.10;
constexpr double kWristFromRoot_m = 0.18 + 0.28 + 0.25;
constexpr double kRoot0_m = 1.5, kRoot1_m = 0.9, kDuration_s = 1.0;

std::string reaching_person_bvh() {
  return "HIERARCHY\n"
         "ROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
         " JOINT LeftHip\n {\n  OFFSET 0.1 -0.1 0\n  CHANNELS 0\n"
         "  JOINT LeftKnee\n  {\n   OFFSET 0 -0.45 0\n   CHANNELS 0\n"
         "   JOINT LeftAnkle\n   {\n    OFFSET 0 -0.45 0\n    CHANNELS 0\n    End Site\n    {\n     OFFSET 0 -0.05 0.15\n    }\n   }\n  }\n }\n"
         " JOINT RightHip\n {\n  OFFSET -0.1 -0.1 0\n  CHANNELS 0\n"
         "  JOINT RightKnee\n  {\n   OFFSET 0 -0.45 0\n   CHANNELS 0\n"
         "   JOINT RightAnkle\n   {\n    OFFSET 0 -0.45 0\n    CHANNELS 0\n    End Site\n    {\n     OFFSET 0 -0.05 0.15\n    }\n   }\n  }\n }\n"
         " JOINT Chest\n {\n  OFFSET 0 0.25 0\n  CHANNELS 0\n"
         "  JOINT Neck\n  {\n   OFFSET 0 0.25 0\n   CHANNELS 0\n"
         "   JOINT Head\n   {\n    OFFSET 0 0.1 0\n    CHANNELS 0\n    End Site\n    {\n     OFFSET 0 0.15 0\n    }\n   }\n  }\n"
         "  JOINT LeftShoulder\n  {\n   OFFSET 0.18 0.2 0\n   CHANNELS 0\n"
         "   JOINT LeftElbow\n   {\n    OFFSET 0 -0.28 0\n    CHANNELS 0\n"
         "    JOINT LeftWrist\n    {\n     OFFSET 0 -0.25 0\n     CHANNELS 0\n     End Site\n     {\n      OFFSET 0 -0.08 0\n     }\n    }\n   }\n  }\n"
         "  JOINT RightShoulder\n  {\n   OFFSET -0.18 0.2 0\n   CHANNELS 0\n"
         "   JOINT RightElbow\n   {\n    OFFSET -0.28 0 0\n    CHANNELS 0\n"
         "    JOINT RightWrist\n    {\n     OFFSET -0.25 0 0\n     CHANNELS 0\n"
         "     JOINT RFingers\n     {\n      OFFSET -0.08 0 0\n      CHANNELS 0\n      End Site\n      {\n       OFFSET -0.10 0 0\n      }\n     }\n"
         "    }\n   }\n  }\n }\n}\n"
         "MOTION\nFrames: 2\nFrame Time: 1.0\n1.5 1.0 0\n0.9 1.0 0\n";
}

// One link: a vertical post of radius 0.05 m from the floor to 2 m at the world origin; the other
// five bodies have no geometry. Held still.
RobotModel post() {
  RobotModel m;
  m.name = "post";
  m.link_paths[0] = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 2.0)};
  m.link_radius_m = {0.05, 0.0, 0.0, 0.0, 0.0, 0.0};
  return m;
}

TaskSchedule still() {
  RobotTask t;
  t.trajectory.t = {0.0, 2.0};
  t.trajectory.q = {JointVector::Zero(), JointVector::Zero()};
  return {t};
}

TEST(WholeBodyTruth, FingertipTouchesThePostWhenTheEighteenPointsDoNot) {
  test::TempDir dir;
  test::write_file(dir / "reach.bvh", reaching_person_bvh());
  HierarchyMotion body;
  const Recording points = read_bvh(dir / "reach.bvh", {}, &body);
  const RobotModel robot = post();

  // Closed form: the fingertip moves along x at 0.6 m/s, 1.45 m up, straight at the post's axis;
  // the finger lies along x, so its tip is its point nearest the axis. The surfaces meet when the
  // tip is finger radius + post radius from the axis.
  const double speed = (kRoot0_m - kRoot1_m) / kDuration_s;
  const double touch = BoneCapsuleRadii{}.finger + 0.05;
  const double t_contact = (kRoot0_m - kTipFromRoot_m - touch) / speed;
  ASSERT_GT(t_contact, 0.5);
  ASSERT_LT(t_contact, 0.95);
  const GroundTruth whole = whole_body_ground_truth(body, robot, still(), 0.0, kDuration_s);
  EXPECT_EQ(whole.body_model, TruthBodyModel::WholeBody);
  ASSERT_TRUE(whole.collides());
  EXPECT_GE(whole.first_contact(), t_contact - 1e-9);
  EXPECT_LE(whole.first_contact(), t_contact + whole.step_s + 1e-9);  // the first 2 ms step at or after it
  EXPECT_EQ(whole.contacts.front().body_part, BodyPart::RHand);
  EXPECT_EQ(whole.contacts.front().link, 0U);
  EXPECT_NEAR(whole.min_distance_m, (kRoot1_m - kTipFromRoot_m) - touch, 1e-9);  // at the end, tip 1 cm from the axis
  EXPECT_NEAR(whole.min_distance_time_s, kDuration_s, 1e-9);

  // The 18 points end at the wrist: a 6 cm hand sphere there comes no closer than
  // 0.19 − 0.06 − 0.05 = 0.08 m, at the end.
  const GroundTruth coco = ground_truth(points, robot, still(), 0.0, kDuration_s);
  EXPECT_EQ(coco.body_model, TruthBodyModel::Points18);
  EXPECT_FALSE(coco.collides());
  EXPECT_NEAR(coco.min_distance_m, (kRoot1_m - kWristFromRoot_m) - HumanCapsuleRadii{}.hand - 0.05, 1e-9);
  EXPECT_EQ(describe_truth_model(coco), "18 points, 19 capsules");
}

// The post turning about its own axis at ω (joint 0): the surface point the fingertip touches
// moves at ω × 0.05 m (closed form). Above 0.05 m/s the contact is one with a moving robot; a
// robot the timeline holds at rest (closed loop, stopped) touches as a stopped one.
TEST(WholeBodyTruth, AContactIsMovingWhenTheTouchingSurfacePointIsFasterThanFiveCentimetresASecond) {
  test::TempDir dir;
  test::write_file(dir / "reach.bvh", reaching_person_bvh());
  HierarchyMotion body;
  (void)read_bvh(dir / "reach.bvh", {}, &body);
  const RobotModel robot = post();
  const auto turning = [](double omega) {
    TaskSchedule s = still();
    s.front().trajectory.q.back()[0] = omega * s.front().trajectory.t.back();
    return s;
  };
  for (const double omega : {2.0, 0.5}) {  // 0.10 m/s and 0.025 m/s at the surface
    const GroundTruth gt = whole_body_ground_truth(body, robot, turning(omega), 0.0, kDuration_s);
    ASSERT_EQ(gt.contacts.size(), 1U) << omega;
    EXPECT_NEAR(gt.contacts.front().link_speed_mps, omega * 0.05, 1e-6) << omega;
    EXPECT_EQ(gt.contacts_moving(), omega * 0.05 > kMovingContactSpeed_mps ? 1U : 0U) << omega;
    EXPECT_EQ(gt.contacts_stopped(), omega * 0.05 > kMovingContactSpeed_mps ? 0U : 1U) << omega;
    // The 18 points never touch (the hand sphere ends 8 cm short, above); their closest approach,
    // at the end, is the right hand to the turning post, whose surface moves at ω × 0.05 m.
    const Recording points = read_bvh(dir / "reach.bvh");
    const GroundTruth near_miss = ground_truth(points, robot, turning(omega), 0.0, kDuration_s);
    ASSERT_FALSE(near_miss.collides()) << omega;
    EXPECT_NEAR(near_miss.min_distance_time_s, kDuration_s, 1e-9) << omega;
    EXPECT_EQ(near_miss.closest_part, BodyPart::RHand) << omega;
    EXPECT_EQ(near_miss.closest_link, 0U) << omega;
    EXPECT_NEAR(near_miss.closest_link_speed_mps, omega * 0.05, 1e-6) << omega;
  }
  // Closed loop: the robot came to rest at schedule time 0.2 s and stays there.
  const ScheduleClockLimits limits{1.0 / 0.53, 2.0};
  ScheduleTimeline at_rest(limits);
  at_rest.record(ScheduleClock(limits, 0.0, 0.2, 0.0), 0.0);
  const GroundTruth held = whole_body_ground_truth(body, robot, turning(2.0), 0.0, kDuration_s, 0.002, {}, nullptr, &at_rest);
  ASSERT_EQ(held.contacts.size(), 1U);
  EXPECT_NEAR(held.contacts.front().link_speed_mps, 0.0, 1e-9);
  EXPECT_EQ(held.contacts_stopped(), 1U);
  EXPECT_NEAR(held.closest_link_speed_mps, 0.0, 1e-9);  // the closest approach too is with a robot at rest
}

TEST(WholeBodyTruth, EveryBoneIsACapsuleOfItsClass) {
  test::TempDir dir;
  test::write_file(dir / "reach.bvh", reaching_person_bvh());
  HierarchyMotion body;
  (void)read_bvh(dir / "reach.bvh", {}, &body);
  // 17 joints and 5 End Sites; every point but the root ends one bone.
  ASSERT_EQ(body.point_count(), 22U);
  const std::vector<BoneCapsule> bones = bone_capsules(body);
  ASSERT_EQ(bones.size(), 21U);
  const auto class_of = [&](const std::string& child) {
    for (const BoneCapsule& b : bones)
      if (body.names[b.to] == child) return b.bone_class;
    ADD_FAILURE() << "no bone ends at " << child;
    return BoneClass::Trunk;
  };
  // Written out from the hierarchy above, bone by bone (named by the point it ends at).
  EXPECT_EQ(class_of("LeftHip"), BoneClass::HipGirdle);
  EXPECT_EQ(class_of("LeftKnee"), BoneClass::Thigh);
  EXPECT_EQ(class_of("LeftAnkle"), BoneClass::Shin);
  EXPECT_EQ(class_of("LeftAnkle.End Site"), BoneClass::Toe);
  EXPECT_EQ(class_of("Chest"), BoneClass::Trunk);
  EXPECT_EQ(class_of("Neck"), BoneClass::Trunk);
  EXPECT_EQ(class_of("Head"), BoneClass::Neck);
  EXPECT_EQ(class_of("Head.End Site"), BoneClass::Head);
  EXPECT_EQ(class_of("RightShoulder"), BoneClass::ShoulderGirdle);
  EXPECT_EQ(class_of("RightElbow"), BoneClass::UpperArm);
  EXPECT_EQ(class_of("RightWrist"), BoneClass::Forearm);
  EXPECT_EQ(class_of("RFingers"), BoneClass::Palm);
  EXPECT_EQ(class_of("RFingers.End Site"), BoneClass::Finger);
  EXPECT_EQ(class_of("LeftWrist.End Site"), BoneClass::Finger);
  const BoneCapsuleRadii r;
  for (const BoneCapsule& b : bones) {
    if (b.bone_class == BoneClass::Finger) {
      EXPECT_EQ(b.radius_m, r.finger);
    }
    if (b.bone_class == BoneClass::Palm) {
      EXPECT_EQ(b.body_part, BodyPart::RHand);
    }
  }
}

}  // namespace
}  // namespace sweepwatch
