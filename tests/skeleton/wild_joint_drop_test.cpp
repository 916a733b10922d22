// The per-joint form of the §3.2 filter (drop_wild_joints): which joints a frame with segments out
// of tolerance loses, checked against the rule as documented in plausibility_filter.hpp, and against
// a brute-force measurement of every segment after.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sweepwatch/skeleton/plausibility_filter.hpp"
#include "sequenced_draws.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// Brute force, independent of the filter: is the segment measured with both ends observed, and
// is it within nominal ± tolerance?
bool both_ends_observed(const SkeletonFrame& f, Segment s) {
  const Bone e = segment_ends(s);
  return f[e.from].observed() && f[e.to].observed();
}
bool within_tolerance(const SkeletonFrame& f, const BodyProfile& p, Segment s) {
  const Bone e = segment_ends(s);
  const double d = std::sqrt((f[e.from].position - f[e.to].position).squaredNorm());
  return std::abs(d - p[s].nominal_m) <= p[s].tolerance_m;
}

// Bit for bit (a NaN position equals a NaN position with the same bits); padding left out.
bool joint_bytes_equal(const JointState& a, const JointState& b) {
  return std::memcmp(a.position.data(), b.position.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(&a.confidence, &b.confidence, sizeof a.confidence) == 0 && a.status == b.status && a.mapped_to == b.mapped_to;
}
bool frame_bytes_equal(const SkeletonFrame& a, const SkeletonFrame& b) {
  bool same = std::memcmp(&a.timestamp, &b.timestamp, sizeof a.timestamp) == 0 && a.camera_id == b.camera_id && a.person_id == b.person_id;
  for (Joint j : kAllJoints) same = same && joint_bytes_equal(a[j], b[j]);
  return same;
}

// A real frame (CMU 07_01, the walk), every joint observed and every segment within tolerance.
SkeletonFrame plausible_walk_frame(std::size_t i = 100) { return test::cmu_walk().frames[i]; }

// A point `distance` from joint j, perpendicular to the world's z axis and to the segment towards
// its parent (a wild point off the limb).
void place_wild(SkeletonFrame& f, Joint j, double distance) {
  f.observe(j, f[j].position + Eigen::Vector3d(distance, distance, 0.0) / std::sqrt(2.0));
}

WildJointDrop drop_by_rule(SkeletonFrame& f, const BodyProfile& p) { return drop_wild_joints(f, p, check_plausibility(f, p)); }

std::uint32_t joint_bits(const std::vector<Joint>& js) {
  std::uint32_t b = 0;
  for (Joint j : js) b |= 1U << index(j);
  return b;
}

TEST(WildJointDrop, OneWildLimbJointDropsWhatTheRuleNamesAndKeepsEveryOtherJoint) {
  // Each case: the joint moved, the segments that then fail and pass (checked first, so that the
  // expectation follows from the rule), and what goes.
  struct Case {
    Joint moved;
    double distance;
    std::vector<Segment> failing, passing;
    std::vector<Joint> dropped;
    int wild, beyond;
  };
  const std::vector<Case> cases = {
      // A wild wrist: its forearm fails, the elbow is vouched for by the upper arm.
      {Joint::LWrist, 0.8, {Segment::LForearm}, {Segment::LUpperArm}, {Joint::LWrist}, 1, 0},
      // A wild elbow: both its segments fail; the shoulder has no other segment to vouch for it,
      // the wrist's one segment is the failing forearm: the arm goes, nothing else.
      {Joint::RElbow, 0.6, {Segment::RUpperArm, Segment::RForearm}, {}, {Joint::RShoulder, Joint::RElbow, Joint::RWrist}, 3, 0},
      // A wild shoulder: the upper arm fails, the forearm passes; the elbow is the failing segment's
      // distal end and the wrist hangs beyond it.
      {Joint::LShoulder, 0.6, {Segment::LUpperArm}, {Segment::LForearm}, {Joint::LShoulder, Joint::LElbow, Joint::LWrist}, 2, 1},
      // A wild knee (in this frame its shin still passes): the hip is vouched for by its torso
      // segment; the knee goes, the ankle beyond it.
      {Joint::RKnee, 0.6, {Segment::RThigh}, {Segment::RTorso, Segment::RShin}, {Joint::RKnee, Joint::RAnkle}, 1, 1},
  };
  const BodyProfile p = default_adult_profile();
  for (const Case& c : cases) {
    SkeletonFrame f = plausible_walk_frame();
    ASSERT_TRUE(check_plausibility(f, p).accepted());
    place_wild(f, c.moved, c.distance);
    for (Segment s : c.failing) ASSERT_FALSE(within_tolerance(f, p, s)) << joint_name(c.moved) << " " << segment_name(s);
    for (Segment s : c.passing) ASSERT_TRUE(within_tolerance(f, p, s)) << joint_name(c.moved) << " " << segment_name(s);
    const SkeletonFrame before = f;
    const WildJointDrop d = drop_by_rule(f, p);
    ASSERT_TRUE(d.kept()) << joint_name(c.moved);
    EXPECT_EQ(d.joints, joint_bits(c.dropped)) << joint_name(c.moved);
    EXPECT_EQ(d.wild, c.wild) << joint_name(c.moved);
    EXPECT_EQ(d.beyond, c.beyond) << joint_name(c.moved);
    for (Joint j : kAllJoints) {
      if (d.dropped(j)) {
        EXPECT_TRUE(f[j].missing()) << joint_name(c.moved) << " " << joint_name(j);
      } else {
        EXPECT_TRUE(joint_bytes_equal(f[j], before[j])) << joint_name(c.moved) << " " << joint_name(j);
      }
    }
    std::uint8_t judged = 0;
    for (Segment s : kAllSegments) {
      if (!both_ends_observed(f, s)) continue;
      ++judged;
      EXPECT_TRUE(within_tolerance(f, p, s)) << joint_name(c.moved) << " " << segment_name(s);
    }
    EXPECT_EQ(d.filter.segments_checked, judged) << joint_name(c.moved);
  }
}

TEST(WildJointDrop, AWildNoseDropsTheNoseOnly) {
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = plausible_walk_frame();
  // 0.45 m from the neck: within drop_wild_face_points' 0.5 m, outside the nose–neck tolerance.
  const Eigen::Vector3d up = (f[Joint::Nose].position - f[Joint::Neck].position).normalized();
  f.observe(Joint::Nose, f[Joint::Neck].position + 0.45 * up);
  const WildJointDrop d = drop_by_rule(f, p);
  ASSERT_TRUE(d.kept());
  EXPECT_EQ(d.joints, joint_bits({Joint::Nose}));
  for (Joint j : {Joint::REye, Joint::LEye, Joint::REar, Joint::LEar}) EXPECT_TRUE(f[j].observed()) << joint_name(j);
}

TEST(WildJointDrop, AWildHipOrNeckRejectsTheFrameUnchanged) {
  const BodyProfile p = default_adult_profile();
  for (Joint j : {Joint::RHip, Joint::LHip, Joint::Neck}) {
    SkeletonFrame f = plausible_walk_frame();
    place_wild(f, j, 0.6);
    const SkeletonFrame before = f;
    const FilterResult whole = check_plausibility(f, p);
    ASSERT_FALSE(whole.accepted()) << joint_name(j);
    const WildJointDrop d = drop_wild_joints(f, p, whole);
    EXPECT_FALSE(d.kept()) << joint_name(j);
    EXPECT_EQ(d.filter.segment, whole.segment) << joint_name(j);
    EXPECT_EQ(d.joints, 0U);
    for (Joint k : kAllJoints) EXPECT_TRUE(joint_bytes_equal(f[k], before[k])) << joint_name(j) << " " << joint_name(k);
  }
}

TEST(WildJointDrop, AThighOrNoseWithoutATorsoSegmentToVouchForItsEndRejects) {
  // The hips not observed: the neck is judged by nothing but the nose–neck segment.
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = plausible_walk_frame();
  f.clear(Joint::RHip);
  f.clear(Joint::LHip);
  const Eigen::Vector3d up = (f[Joint::Nose].position - f[Joint::Neck].position).normalized();
  f.observe(Joint::Nose, f[Joint::Neck].position + 0.45 * up);
  EXPECT_FALSE(drop_by_rule(f, p).kept());
  // The neck not observed: the hip is judged by nothing but its thigh.
  SkeletonFrame g = plausible_walk_frame();
  g.clear(Joint::Neck);
  place_wild(g, Joint::LKnee, 0.6);
  EXPECT_FALSE(drop_by_rule(g, p).kept());
}

TEST(WildJointDrop, MoreJointsThanTheBoundRejectTheFrame) {
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = plausible_walk_frame();
  for (Joint j : {Joint::RWrist, Joint::LWrist, Joint::RAnkle, Joint::LAnkle}) place_wild(f, j, 0.8);
  SkeletonFrame four = f;
  EXPECT_TRUE(drop_by_rule(four, p).kept());  // four: the bound
  const Eigen::Vector3d up = (f[Joint::Nose].position - f[Joint::Neck].position).normalized();
  f.observe(Joint::Nose, f[Joint::Neck].position + 0.45 * up);
  const SkeletonFrame before = f;
  EXPECT_FALSE(drop_by_rule(f, p).kept());
  for (Joint k : kAllJoints) EXPECT_TRUE(joint_bytes_equal(f[k], before[k])) << joint_name(k);
}

TEST(WildJointDrop, APlausibleOrNonFiniteFrameIsLeftAlone) {
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = plausible_walk_frame();
  const SkeletonFrame before = f;
  const WildJointDrop d = drop_by_rule(f, p);
  EXPECT_TRUE(d.kept());
  EXPECT_EQ(d.joints, 0U);
  EXPECT_TRUE(frame_bytes_equal(f, before));
  SkeletonFrame nan = plausible_walk_frame();
  nan.observe(Joint::RWrist, Eigen::Vector3d(std::nan(""), 0, 0));
  const WildJointDrop n = drop_by_rule(nan, p);
  EXPECT_EQ(n.filter.status, FilterStatus::NonFinitePosition);
  EXPECT_EQ(n.joints, 0U);
}

TEST(WildJointDrop, RandomFramesKeepOnlyPlausibleSegmentsAndLoseOnlyWhatTheRuleNames) {
  // Real frames with 0–3 joints moved 0–1 m and tracker-like noise on every joint, some joints
  // hidden. Oracles, each from the input frame by brute force: after a kept frame every judged
  // segment is within tolerance; every joint kept is byte for byte the input's; every joint
  // dropped is the distal end of a segment out of tolerance, or the proximal end of one with no
  // segment within tolerance (the neck and hips: no torso segment), or hangs beyond a dropped
  // joint (its parent dropped); a frame the paper accepts loses nothing; a torso segment out of
  // tolerance rejects.
  const BodyProfile p = default_adult_profile();
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.02);
  const auto& frames = test::cmu_walk().frames;
  std::size_t kept = 0, rejected = 0, dropped_any = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    SkeletonFrame f = frames[static_cast<std::size_t>(unit(rng) * static_cast<double>(frames.size() - 1))];
    for (Joint j : kAllJoints) {
      if (unit(rng) < 0.05) {
        f.clear(j);
        continue;
      }
      f.observe(j, f[j].position + test::draw3(noise, rng));
    }
    const int wild = static_cast<int>(unit(rng) * 4.0);
    for (int w = 0; w < wild; ++w) {
      const Joint j = kAllJoints[static_cast<std::size_t>(unit(rng) * kJointCount) % kJointCount];
      if (!f[j].observed()) continue;
      const Eigen::Vector3d dir = test::draw3(noise, rng).normalized();
      f.observe(j, f[j].position + unit(rng) * dir);
    }
    const SkeletonFrame input = f;
    const FilterResult whole = check_plausibility(f, p);
    const WildJointDrop d = drop_wild_joints(f, p, whole);
    bool torso_fails = false;
    for (Segment s : {Segment::RTorso, Segment::LTorso}) torso_fails = torso_fails || (both_ends_observed(input, s) && !within_tolerance(input, p, s));
    if (whole.accepted()) {
      ASSERT_TRUE(d.kept());
      ASSERT_EQ(d.joints, 0U);
    }
    if (torso_fails) {
      ASSERT_FALSE(d.kept()) << trial;
    }
    if (!d.kept()) {
      ++rejected;
      ASSERT_EQ(d.joints, 0U);
      ASSERT_TRUE(frame_bytes_equal(f, input)) << trial;
      continue;
    }
    ++kept;
    dropped_any += d.joints != 0 ? 1 : 0;
    ASSERT_LE(d.wild + d.beyond, kMaxWildJointsDropped);
    for (Segment s : kAllSegments) {
      if (both_ends_observed(f, s)) {
        ASSERT_TRUE(within_tolerance(f, p, s)) << trial << " " << segment_name(s);
      }
    }
    for (Joint j : kAllJoints) {
      if (!d.dropped(j)) {
        ASSERT_TRUE(joint_bytes_equal(f[j], input[j])) << trial << " " << joint_name(j);
        continue;
      }
      ASSERT_TRUE(input[j].observed() && f[j].missing()) << trial << " " << joint_name(j);
      bool distal_of_failing = false, proximal_unvouched = false;
      for (Segment s : kAllSegments) {
        if (!both_ends_observed(input, s) || within_tolerance(input, p, s)) continue;
        const Bone e = segment_ends(s);
        distal_of_failing = distal_of_failing || e.to == j;
        if (e.from != j) continue;
        bool vouched = false;
        for (Segment t : kAllSegments) {
          const Bone te = segment_ends(t);
          const bool torso = t == Segment::RTorso || t == Segment::LTorso;
          const bool trunk_joint = j == Joint::Neck || j == Joint::RHip || j == Joint::LHip;
          if ((te.from == j || te.to == j) && (torso || !trunk_joint) && both_ends_observed(input, t) && within_tolerance(input, p, t)) vouched = true;
        }
        proximal_unvouched = proximal_unvouched || !vouched;
      }
      const bool beyond = parent(j) && d.dropped(*parent(j));
      ASSERT_TRUE(distal_of_failing || proximal_unvouched || beyond) << trial << " " << joint_name(j);
      ASSERT_FALSE(j == Joint::Neck || j == Joint::RHip || j == Joint::LHip) << trial;
    }
  }
  // The sample holds every kind of outcome (the test can fail).
  EXPECT_GT(kept, 1000U);
  EXPECT_GT(rejected, 100U);
  EXPECT_GT(dropped_any, 300U);
}

}  // namespace
}  // namespace sweepwatch
