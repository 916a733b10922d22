#include "sweepwatch/skeleton/joint.hpp"

#include <set>

#include <gtest/gtest.h>

#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {
namespace {

TEST(Joint, NamesRoundTripAndAreUnique) {
  std::set<std::string_view> names;
  for (Joint j : kAllJoints) {
    EXPECT_EQ(joint_from_name(joint_name(j)), j);
    names.insert(joint_name(j));
  }
  EXPECT_EQ(names.size(), kJointCount);
  EXPECT_FALSE(joint_from_name("left_pinky"));
}

TEST(Joint, IndicesFollowCoco18) {
  EXPECT_EQ(index(Joint::Nose), 0U);
  EXPECT_EQ(index(Joint::Neck), 1U);
  EXPECT_EQ(index(Joint::RWrist), 4U);
  EXPECT_EQ(index(Joint::LWrist), 7U);
  EXPECT_EQ(index(Joint::RHip), 8U);
  EXPECT_EQ(index(Joint::LHip), 11U);
  EXPECT_EQ(index(Joint::LAnkle), 13U);
  EXPECT_EQ(index(Joint::LEar), 17U);
}

TEST(Joint, HierarchyOfFigure5) {
  // wrists → elbows → shoulders → neck, ankles → knees → hips → neck (§3.4).
  EXPECT_EQ(parent(Joint::RWrist), Joint::RElbow);
  EXPECT_EQ(parent(Joint::RElbow), Joint::RShoulder);
  EXPECT_EQ(parent(Joint::RShoulder), Joint::Neck);
  EXPECT_EQ(parent(Joint::LAnkle), Joint::LKnee);
  EXPECT_EQ(parent(Joint::LKnee), Joint::LHip);
  EXPECT_EQ(parent(Joint::LHip), Joint::Neck);
  EXPECT_FALSE(parent(Joint::Neck));
  EXPECT_EQ(depth(Joint::Neck), 0);
  EXPECT_EQ(depth(Joint::LWrist), 3);
  EXPECT_EQ(depth(Joint::RAnkle), 3);
  EXPECT_EQ(depth(Joint::REar), 3);
}

TEST(Joint, EveryJointButTheRootReachesTheNeck) {
  for (Joint j : kAllJoints) {
    int steps = 0;
    Joint k = j;
    while (auto p = parent(k)) {
      k = *p;
      ASSERT_LT(++steps, 5) << joint_name(j);
    }
    EXPECT_EQ(k, Joint::Neck) << joint_name(j);
  }
}

TEST(Joint, ChildIsTheInverseOfParentAlongLimbs) {
  for (Joint j : kAllJoints) {
    if (auto c = child(j)) {
      EXPECT_EQ(parent(*c), j) << joint_name(j);
    }
  }
  EXPECT_FALSE(child(Joint::RWrist));
  EXPECT_FALSE(child(Joint::LAnkle));
}

TEST(Joint, BonesAreTheParentEdges) {
  std::set<Joint> children;
  for (const Bone& b : bones()) {
    EXPECT_EQ(parent(b.to), b.from);
    children.insert(b.to);
  }
  EXPECT_EQ(children.size(), kJointCount - 1);
}

TEST(Segment, NamesRoundTripAndExtremitiesAreMarked) {
  for (Segment s : kAllSegments) EXPECT_EQ(segment_from_name(segment_name(s)), s);
  EXPECT_TRUE(is_extremity(Segment::RForearm));
  EXPECT_TRUE(is_extremity(Segment::LShin));
  EXPECT_TRUE(is_extremity(Segment::Neck));
  EXPECT_FALSE(is_extremity(Segment::RThigh));
  EXPECT_FALSE(is_extremity(Segment::LTorso));
  EXPECT_FALSE(is_extremity(Segment::LUpperArm));
}

TEST(SkeletonFrame, MissingJointIsNanNotZero) {
  SkeletonFrame f;
  for (Joint j : kAllJoints) {
    EXPECT_TRUE(f[j].missing());
    EXPECT_TRUE(f[j].position.array().isNaN().all());
  }
  f.observe(Joint::Neck, Eigen::Vector3d(1, 2, 3), 1.7F);
  EXPECT_TRUE(f[Joint::Neck].observed());
  EXPECT_FLOAT_EQ(f[Joint::Neck].confidence, 1.0F);  // clamped
  f.clear(Joint::Neck);
  EXPECT_TRUE(f[Joint::Neck].position.array().isNaN().all());
  EXPECT_EQ(f.count(JointStatus::Missing), kJointCount);
}

TEST(SkeletonFrame, TransformMovesPresentJointsOnly) {
  SkeletonFrame f;
  f.observe(Joint::Neck, Eigen::Vector3d(1, 0, 0));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 2);
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.transform(T);
  EXPECT_TRUE(f[Joint::Neck].position.isApprox(Eigen::Vector3d(0, 1, 2)));
  EXPECT_TRUE(f[Joint::Nose].position.array().isNaN().all());
}

}  // namespace
}  // namespace sweepwatch
