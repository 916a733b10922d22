#include "sweepwatch/skeleton/plausibility_filter.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A frame whose every segment has exactly its nominal length: joints laid out along axes.
SkeletonFrame nominal_frame(const BodyProfile& p) {
  SkeletonFrame f;
  const Eigen::Vector3d neck(0, 0, 1.5);
  f.observe(Joint::Neck, neck);
  f.observe(Joint::Nose, neck + Eigen::Vector3d(0, 0, p[Segment::Neck].nominal_m));
  for (int side : {-1, 1}) {
    const bool right = side < 0;
    const Eigen::Vector3d sh = neck + Eigen::Vector3d(0, 0.18 * side, 0);
    const Eigen::Vector3d el = sh + Eigen::Vector3d(0, 0, -p[right ? Segment::RUpperArm : Segment::LUpperArm].nominal_m);
    const Eigen::Vector3d wr = el + Eigen::Vector3d(p[right ? Segment::RForearm : Segment::LForearm].nominal_m, 0, 0);
    const double torso = p[right ? Segment::RTorso : Segment::LTorso].nominal_m;
    const double hy = 0.1 * side;
    const Eigen::Vector3d hip = neck + Eigen::Vector3d(0, hy, -std::sqrt(torso * torso - hy * hy));
    const Eigen::Vector3d knee = hip + Eigen::Vector3d(0, 0, -p[right ? Segment::RThigh : Segment::LThigh].nominal_m);
    const Eigen::Vector3d ankle = knee + Eigen::Vector3d(0, 0, -p[right ? Segment::RShin : Segment::LShin].nominal_m);
    f.observe(right ? Joint::RShoulder : Joint::LShoulder, sh);
    f.observe(right ? Joint::RElbow : Joint::LElbow, el);
    f.observe(right ? Joint::RWrist : Joint::LWrist, wr);
    f.observe(right ? Joint::RHip : Joint::LHip, hip);
    f.observe(right ? Joint::RKnee : Joint::LKnee, knee);
    f.observe(right ? Joint::RAnkle : Joint::LAnkle, ankle);
  }
  return f;
}

// Moves the wrist along the forearm so the forearm measures `length`.
void set_forearm(SkeletonFrame& f, double length) {
  f.observe(Joint::RWrist, f[Joint::RElbow].position + Eigen::Vector3d(length, 0, 0));
}

TEST(PlausibilityFilter, NominalFrameIsAcceptedWithAllSegmentsChecked) {
  const BodyProfile p = default_adult_profile();
  const FilterResult r = check_plausibility(nominal_frame(p), p);
  EXPECT_TRUE(r.accepted());
  EXPECT_EQ(r.segments_checked, kSegmentCount);
}

TEST(PlausibilityFilter, ToleranceBoundaryOnBothSides) {
  const BodyProfile p = default_adult_profile();
  const SegmentLimits& l = p[Segment::RForearm];
  for (double sign : {-1.0, 1.0}) {
    SkeletonFrame f = nominal_frame(p);
    set_forearm(f, l.nominal_m + sign * (l.tolerance_m - 1e-6));
    EXPECT_TRUE(check_plausibility(f, p).accepted()) << sign;
    set_forearm(f, l.nominal_m + sign * (l.tolerance_m + 1e-6));
    const FilterResult r = check_plausibility(f, p);
    ASSERT_FALSE(r.accepted()) << sign;
    EXPECT_EQ(r.status, FilterStatus::SegmentOutOfTolerance);
    EXPECT_EQ(r.segment, Segment::RForearm);
    EXPECT_NEAR(r.measured_m, l.nominal_m + sign * (l.tolerance_m + 1e-6), 1e-9);
    EXPECT_DOUBLE_EQ(r.nominal_m, l.nominal_m);
    EXPECT_DOUBLE_EQ(r.tolerance_m, l.tolerance_m);
  }
}

TEST(PlausibilityFilter, ReportsTheSegmentFurthestOutside) {
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = nominal_frame(p);
  set_forearm(f, p[Segment::RForearm].nominal_m + p[Segment::RForearm].tolerance_m + 0.01);
  f.observe(Joint::LKnee, f[Joint::LHip].position + Eigen::Vector3d(0, 0, -(p[Segment::LThigh].nominal_m + 0.5)));
  const FilterResult r = check_plausibility(f, p);
  ASSERT_FALSE(r.accepted());
  EXPECT_EQ(r.segment, Segment::LThigh);
}

TEST(PlausibilityFilter, SegmentWithMissingEndIsLeftToRepair) {
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = nominal_frame(p);
  set_forearm(f, 5.0);  // wild
  f.clear(Joint::RElbow);
  const FilterResult r = check_plausibility(f, p);
  EXPECT_TRUE(r.accepted());
  EXPECT_EQ(r.segments_checked, kSegmentCount - 2);  // upper arm and forearm not judged
}

TEST(PlausibilityFilter, ExtremitiesGetWiderDefaultTolerances) {
  const BodyProfile p = default_adult_profile();
  for (Segment s : kAllSegments)
    for (Segment t : kAllSegments)
      if (is_extremity(s) && !is_extremity(t)) {
        EXPECT_GT(p[s].tolerance_m, p[t].tolerance_m);
      }
}

TEST(PlausibilityFilter, NonFinitePositionIsRejected) {
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = nominal_frame(p);
  f.observe(Joint::LElbow, Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0));
  const FilterResult r = check_plausibility(f, p);
  EXPECT_EQ(r.status, FilterStatus::NonFinitePosition);
  EXPECT_EQ(r.joint, Joint::LElbow);
}

TEST(PlausibilityFilter, AFacePointOutOfReachOfTheNeckIsDropped) {
  // The paper's segments leave the face unjudged; an eye at 1e308 m was accepted. A face point
  // more than 0.5 m from the neck is no head: it is dropped (missing), the frame is kept.
  const BodyProfile p = default_adult_profile();
  for (const Eigen::Vector3d& wild : {Eigen::Vector3d(1e308, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.51)}) {
    SkeletonFrame f = test::cmu_walk().frames[100];
    f.observe(Joint::LEar, f[Joint::Neck].position + wild);
    EXPECT_EQ(drop_wild_face_points(f), 1);
    EXPECT_TRUE(f[Joint::LEar].missing());
    for (Joint j : kAllJoints) {
      if (j != Joint::LEar) {
        EXPECT_TRUE(f[j].observed()) << joint_name(j);
      }
    }
    EXPECT_TRUE(check_plausibility(f, p).accepted());
  }
  SkeletonFrame near = test::cmu_walk().frames[100];
  near.observe(Joint::REar, near[Joint::Neck].position + Eigen::Vector3d(0.0, 0.3, 0.35));  // 0.461 m: still a head
  EXPECT_EQ(drop_wild_face_points(near), 0);
  SkeletonFrame headless = test::cmu_walk().frames[100];
  headless.clear(Joint::Neck);  // no neck to measure from: left to repair, which needs the neck
  headless.observe(Joint::REye, headless[Joint::REye].position + Eigen::Vector3d(0.0, 0.0, 2.0));
  EXPECT_EQ(drop_wild_face_points(headless), 0);
  SkeletonFrame nan = test::cmu_walk().frames[100];
  nan.observe(Joint::Nose, Eigen::Vector3d(std::nan(""), 0.0, 0.0));  // not far: non-finite, which the filter rejects
  EXPECT_EQ(drop_wild_face_points(nan), 0);
  EXPECT_EQ(check_plausibility(nan, p).status, FilterStatus::NonFinitePosition);
}

TEST(PlausibilityFilter, RealCmuClipsPassTheDefaultProfile) {
  const BodyProfile p = default_adult_profile();
  for (const char* clip : {"mocap/cmu/07_01.bvh", "mocap/cmu/79_13.bvh", "mocap/cmu/62_08.bvh", "mocap/bvh11/scaled_131_01.bvh"}) {
    const Recording r = read_bvh(test::data_file(clip));
    std::size_t rejected = 0;
    for (const SkeletonFrame& f : r.frames) rejected += check_plausibility(f, p).accepted() ? 0 : 1;
    EXPECT_EQ(rejected, 0U) << clip;
  }
}

TEST(PlausibilityFilter, WildWristFromRealFrameIsRejected) {
  const BodyProfile p = default_adult_profile();
  SkeletonFrame f = test::cmu_walk().frames[100];
  f.observe(Joint::LWrist, f[Joint::LWrist].position + Eigen::Vector3d(0.0, 0.0, 1.2));  // a §3.1 wild point
  const FilterResult r = check_plausibility(f, p);
  ASSERT_FALSE(r.accepted());
  EXPECT_EQ(r.segment, Segment::LForearm);
}

}  // namespace
}  // namespace sweepwatch
