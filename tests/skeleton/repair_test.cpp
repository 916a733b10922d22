#include "sweepwatch/skeleton/repair.hpp"

#include <gtest/gtest.h>

#include "sweepwatch/skeleton/torso_frame.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const SkeletonFrame& real_frame() { return test::cmu_walk().frames[150]; }

struct ChainCase {
  bool missing[3];
  Joint expected[3];  // where each chain joint must end up (itself when observed)
};

// Right arm chain shoulder, elbow, wrist: all 2³ patterns, with the mapping of Fig. 5 (a), (b).
const ChainCase kArmCases[] = {
    {{false, false, false}, {Joint::RShoulder, Joint::RElbow, Joint::RWrist}},
    {{false, false, true}, {Joint::RShoulder, Joint::RElbow, Joint::RElbow}},
    {{false, true, false}, {Joint::RShoulder, Joint::RShoulder, Joint::RWrist}},
    {{false, true, true}, {Joint::RShoulder, Joint::RShoulder, Joint::RShoulder}},  // Fig. 5 (a)
    {{true, false, false}, {Joint::Neck, Joint::RElbow, Joint::RWrist}},
    {{true, false, true}, {Joint::Neck, Joint::RElbow, Joint::RElbow}},
    {{true, true, false}, {Joint::Neck, Joint::Neck, Joint::RWrist}},
    {{true, true, true}, {Joint::Neck, Joint::Neck, Joint::Neck}},  // Fig. 5 (b)
};

TEST(Repair, AllMissingPatternsOfAnArmChain) {
  const Joint chain[3] = {Joint::RShoulder, Joint::RElbow, Joint::RWrist};
  const BodyProfile p = default_adult_profile();
  for (const ChainCase& c : kArmCases) {
    SkeletonFrame f = real_frame();
    const SkeletonFrame original = f;
    for (int i = 0; i < 3; ++i)
      if (c.missing[i]) f.clear(chain[i]);
    const RepairResult r = repair(f, p);
    ASSERT_TRUE(r.ok());
    int n_missing = 0;
    for (int i = 0; i < 3; ++i) {
      const JointState& s = f[chain[i]];
      const std::string what = std::string(joint_name(chain[i])) + " pattern " + std::to_string(c.missing[0]) +
                               std::to_string(c.missing[1]) + std::to_string(c.missing[2]);
      if (!c.missing[i]) {
        EXPECT_TRUE(s.observed()) << what;
        EXPECT_EQ(s.position, original[chain[i]].position) << what;
        continue;
      }
      ++n_missing;
      EXPECT_TRUE(s.repaired()) << what;
      EXPECT_EQ(s.mapped_to, c.expected[i]) << what;
      EXPECT_EQ(s.position, original[c.expected[i]].position) << what;
      EXPECT_EQ(s.confidence, 0.0F) << what;
    }
    EXPECT_EQ(r.joints_repaired, n_missing);
  }
}

TEST(Repair, AllMissingPatternsOfALegChain) {
  const Joint chain[3] = {Joint::LHip, Joint::LKnee, Joint::LAnkle};
  const BodyProfile p = default_adult_profile();
  for (int bits = 0; bits < 8; ++bits) {
    SkeletonFrame f = real_frame();
    const SkeletonFrame original = f;
    bool missing[3];
    for (int i = 0; i < 3; ++i) {
      missing[i] = (bits >> (2 - i)) & 1;
      if (missing[i]) f.clear(chain[i]);
    }
    const SkeletonFrame before = f;
    const RepairResult r = repair(f, p);
    if (missing[0]) {
      // The torso frame (eqs 1–7) needs both hips: such a frame cannot be repaired.
      EXPECT_EQ(r.status, RepairStatus::LHipMissing) << bits;
      for (Joint j : kAllJoints) EXPECT_EQ(f[j].status, before[j].status) << bits;
      continue;
    }
    ASSERT_TRUE(r.ok()) << bits;
    const Joint knee_to = Joint::LHip;
    const Joint ankle_to = missing[1] ? Joint::LHip : Joint::LKnee;
    if (missing[1]) {
      EXPECT_EQ(f[Joint::LKnee].mapped_to, knee_to);
      EXPECT_EQ(f[Joint::LKnee].position, original[knee_to].position);
    }
    if (missing[2]) {
      EXPECT_EQ(f[Joint::LAnkle].mapped_to, ankle_to);
      EXPECT_EQ(f[Joint::LAnkle].position, original[ankle_to].position);
    }
  }
}

TEST(Repair, NeckMissingCannotBeRepaired) {
  SkeletonFrame f = real_frame();
  f.clear(Joint::Neck);
  EXPECT_EQ(repair(f, default_adult_profile()).status, RepairStatus::NeckMissing);
  SkeletonFrame g = real_frame();
  g.clear(Joint::RHip);
  EXPECT_EQ(repair(g, default_adult_profile()).status, RepairStatus::RHipMissing);
}

TEST(Repair, NoseFromEyesThenEarsThenNeck) {
  const BodyProfile p = default_adult_profile();
  const SkeletonFrame base = real_frame();
  const TorsoFrame torso = torso_frame(base[Joint::Neck].position, base[Joint::RHip].position, base[Joint::LHip].position);

  SkeletonFrame eyes = base;
  eyes.clear(Joint::Nose);
  ASSERT_TRUE(repair(eyes, p).ok());
  EXPECT_TRUE(eyes[Joint::Nose].repaired());
  EXPECT_TRUE(eyes[Joint::Nose].position.isApprox(0.5 * (base[Joint::REye].position + base[Joint::LEye].position)));
  EXPECT_EQ(eyes[Joint::Nose].mapped_to, Joint::REye);

  SkeletonFrame ears = base;
  for (Joint j : {Joint::Nose, Joint::REye, Joint::LEye}) ears.clear(j);
  ASSERT_TRUE(repair(ears, p).ok());
  const Eigen::Vector3d expect_ears = 0.5 * (base[Joint::REar].position + base[Joint::LEar].position) +
                                      p.dimensions.nose_ahead_of_ears_m * torso.u_z();
  EXPECT_TRUE(ears[Joint::Nose].position.isApprox(expect_ears));
  // The eyes then fall back to the approximated nose.
  EXPECT_EQ(ears[Joint::REye].mapped_to, Joint::Nose);
  EXPECT_EQ(ears[Joint::REye].position, ears[Joint::Nose].position);

  SkeletonFrame none = base;
  for (Joint j : {Joint::Nose, Joint::REye, Joint::LEye, Joint::REar, Joint::LEar}) none.clear(j);
  const RepairResult r = repair(none, p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.joints_repaired, 5);
  EXPECT_EQ(none[Joint::Nose].mapped_to, Joint::Neck);
  const Eigen::Vector3d expect_neck = base[Joint::Neck].position - p.dimensions.nose_above_neck_m * torso.u_x() +
                                      p.dimensions.nose_ahead_of_neck_m * torso.u_z();
  EXPECT_TRUE(none[Joint::Nose].position.isApprox(expect_neck));
  EXPECT_EQ(none[Joint::LEar].mapped_to, Joint::Nose);
  // The torso frame is anatomical: up (−u_x) points up in the Z-up mocap import.
  EXPECT_GT((-torso.u_x()).z(), 0.9);
}

TEST(Repair, EarFallsBackToItsObservedEye) {
  SkeletonFrame f = real_frame();
  f.clear(Joint::LEar);
  ASSERT_TRUE(repair(f, default_adult_profile()).ok());
  EXPECT_EQ(f[Joint::LEar].mapped_to, Joint::LEye);
  EXPECT_EQ(f[Joint::LEar].position, real_frame()[Joint::LEye].position);
}

TEST(Repair, CompleteFrameIsUntouched) {
  SkeletonFrame f = real_frame();
  const RepairResult r = repair(f, default_adult_profile());
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.joints_repaired, 0);
  for (Joint j : kAllJoints) EXPECT_EQ(f[j].position, real_frame()[j].position);
}

}  // namespace
}  // namespace sweepwatch
