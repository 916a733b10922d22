#include "sweepwatch/human/boundary_curves.hpp"

#include <random>

#include <gtest/gtest.h>

#include "sweepwatch/skeleton/repair.hpp"
#include "test_support.hpp"
#include "sequenced_draws.hpp"

namespace sweepwatch {
namespace {

// A person standing at the origin facing +x, arms hanging slightly out, z up, left = +y.
SkeletonFrame standing() {
  SkeletonFrame f;
  f.observe(Joint::Neck, {0, 0, 1.5});
  f.observe(Joint::Nose, {0.08, 0, 1.65});
  f.observe(Joint::REye, {0.06, -0.03, 1.69});
  f.observe(Joint::LEye, {0.06, 0.03, 1.69});
  f.observe(Joint::REar, {0.0, -0.075, 1.66});
  f.observe(Joint::LEar, {0.0, 0.075, 1.66});
  for (int side : {-1, 1}) {
    const double y = 0.18 * side;
    const bool r = side < 0;
    f.observe(r ? Joint::RShoulder : Joint::LShoulder, {0, y, 1.5});
    f.observe(r ? Joint::RElbow : Joint::LElbow, {0, 1.1 * y, 1.2});
    f.observe(r ? Joint::RWrist : Joint::LWrist, {0.1, 1.2 * y, 0.95});
    f.observe(r ? Joint::RHip : Joint::LHip, {0, 0.1 * side, 1.0});
    f.observe(r ? Joint::RKnee : Joint::LKnee, {0.02, 0.1 * side, 0.55});
    f.observe(r ? Joint::RAnkle : Joint::LAnkle, {0, 0.1 * side, 0.1});
  }
  return f;
}

CurveSet curves_of(const SkeletonFrame& f, HumanCurveFrames* frames = nullptr) {
  CurveSet c = make_human_curve_set();
  EXPECT_EQ(build_human_curves(f, default_adult_profile(), c, frames), CurveStatus::Ok);
  return c;
}

const Eigen::Vector3d& bp(const CurveSet& c, std::uint32_t paper_index) { return c.points[paper_index - 1]; }

TEST(BoundaryCurves, LayoutMatchesFigure2) {
  const CurveSet c = make_human_curve_set();
  ASSERT_EQ(c.curves.size(), kHumanCurveCount);
  EXPECT_EQ(c.curves[0].count, kPrimaryCurvePoints);
  EXPECT_TRUE(c.curves[0].closed);
  EXPECT_EQ(label_body_part(c.labels[kBP22Crotch - 1]), BodyPart::RThigh);
  EXPECT_EQ(label_body_part(c.labels[2]), BodyPart::RHand);  // BP3 → BP4 across the right hand
  EXPECT_EQ(label_segment(c.labels[5]), 5U);
}

TEST(BoundaryCurves, Equations8To10And16To17AtTheirAnalyticPositions) {
  const SkeletonFrame f = standing();
  HumanCurveFrames frames;
  const CurveSet c = curves_of(f, &frames);
  // Torso frame of the standing pose: u_x = down, u_y = left (+y), u_z = forward (+x).
  EXPECT_TRUE(bp(c, kBP7RightNeck).isApprox(Eigen::Vector3d(0, -0.08, 1.57), 1e-12));  // eq. 8
  EXPECT_TRUE(bp(c, kBP10LeftNeck).isApprox(Eigen::Vector3d(0, 0.08, 1.57), 1e-12));   // eq. 9
  EXPECT_TRUE(bp(c, kBP22Crotch).isApprox(Eigen::Vector3d(0, 0, 0.9), 1e-12));          // eq. 10
  // Head frame from both eyes (eqs 11–15): h_x = +y exactly; h_z ⟂ h_x and the nose→neck line.
  EXPECT_EQ(frames.head.source, HeadFrameSource::Eyes);
  const Eigen::Vector3d hi = f[Joint::Neck].position - f[Joint::Nose].position;
  const Eigen::Vector3d hx(0, 1, 0);
  const Eigen::Vector3d hz = hi.cross(hx).normalized();
  const Eigen::Vector3d hy = hz.cross(hx);
  const Eigen::Vector3d pn = f[Joint::Nose].position;
  EXPECT_TRUE(bp(c, kBP8HeadRight).isApprox(pn - 0.11 * hx + 0.15 * hy, 1e-12));  // eq. 16
  EXPECT_TRUE(bp(c, kBP9HeadLeft).isApprox(pn + 0.11 * hx + 0.15 * hy, 1e-12));   // eq. 17
  EXPECT_GT(hz.x(), 0.8);  // facing forward, tilted with the nose–neck line
}

TEST(BoundaryCurves, JointPointsLieOnTheBisectorAtHalfWidth) {
  const SkeletonFrame f = standing();
  const CurveSet c = curves_of(f);
  const BodyDimensions d = default_adult_profile().dimensions;
  // Right elbow: BP2 (inner) and BP5 (outer) are ±w along the bisector of eq. 21 in the torso
  // plane (here the y–z plane, u_z = +x).
  const auto proj = [](Eigen::Vector3d u) { u.x() = 0; return u; };
  const Eigen::Vector3d e = f[Joint::RElbow].position;
  const Eigen::Vector3d b =
      (proj(f[Joint::RShoulder].position - e).normalized() + proj(f[Joint::RWrist].position - e).normalized()).normalized();
  const Eigen::Vector3d inner = bp(c, 2) - e;
  const Eigen::Vector3d outer = bp(c, 5) - e;
  EXPECT_NEAR(inner.norm(), d.arm_half_width_m, 1e-12);
  EXPECT_NEAR(std::abs(inner.normalized().dot(b)), 1.0, 1e-12);
  EXPECT_TRUE(outer.isApprox(-inner, 1e-12));
  // Inner means towards the body: the right armpit BP1 lies nearer the midline than the shoulder.
  EXPECT_GT(bp(c, 1).y(), f[Joint::RShoulder].position.y());
  EXPECT_LT(bp(c, 16).y(), f[Joint::LShoulder].position.y());
  // Hand points are normal to the direction to the parent, centred hand_length beyond the wrist.
  const Eigen::Vector3d w = f[Joint::RWrist].position;
  const Eigen::Vector3d hand = w + d.hand_length_m * (w - e).normalized();
  EXPECT_NEAR((bp(c, 3) - hand).dot(proj(w - e).normalized()), 0.0, 1e-12);
  EXPECT_NEAR((bp(c, 3) - hand).norm(), d.hand_half_width_m, 1e-12);
  EXPECT_TRUE((0.5 * (bp(c, 3) + bp(c, 4))).isApprox(hand, 1e-12));
  // With no hand length, the paper's points: at the wrist itself.
  BodyProfile paper = default_adult_profile();
  paper.dimensions.hand_length_m = 0.0;
  CurveSet at_wrist = make_human_curve_set();
  ASSERT_EQ(build_human_curves(f, paper, at_wrist), CurveStatus::Ok);
  EXPECT_TRUE((0.5 * (bp(at_wrist, 3) + bp(at_wrist, 4))).isApprox(w, 1e-12));
}

TEST(BoundaryCurves, AWideningMovesOnlyItsJointsPointsAndByItsAmount) {
  const SkeletonFrame f = standing();
  const BodyProfile profile = default_adult_profile();
  const BodyDimensions& d = profile.dimensions;
  const CurveSet plain = curves_of(f);
  JointWidening widen{};
  widen[index(Joint::RWrist)] = 0.03;
  widen[index(Joint::LElbow)] = 0.02;
  CurveSet grown = make_human_curve_set();
  ASSERT_EQ(build_human_curves(f, profile, grown, nullptr, &widen), CurveStatus::Ok);
  // The right hand: 3 cm wider either side of a centre 3 cm farther beyond the wrist.
  const Eigen::Vector3d w = f[Joint::RWrist].position;
  const Eigen::Vector3d e = f[Joint::RElbow].position;
  const Eigen::Vector3d hand = w + (d.hand_length_m + 0.03) * (w - e).normalized();
  EXPECT_TRUE((0.5 * (bp(grown, 3) + bp(grown, 4))).isApprox(hand, 1e-12));
  EXPECT_NEAR((bp(grown, 3) - hand).norm(), d.hand_half_width_m + 0.03, 1e-12);
  // The left elbow: BP12 (outer) and BP15 (inner) 2 cm farther out along the same direction.
  const Eigen::Vector3d le = f[Joint::LElbow].position;
  for (const std::uint32_t k : {12U, 15U}) {
    EXPECT_NEAR((bp(grown, k) - le).norm(), d.arm_half_width_m + 0.02, 1e-12) << "BP" << k;
    EXPECT_TRUE((bp(grown, k) - le).normalized().isApprox((bp(plain, k) - le).normalized(), 1e-12)) << "BP" << k;
  }
  // Every other point where it was, bit for bit: the primary curve's and the side profiles'.
  const Curve& r_arm = plain.curves[static_cast<std::size_t>(HumanCurve::RArmSide)];
  const Curve& l_arm = plain.curves[static_cast<std::size_t>(HumanCurve::LArmSide)];
  std::size_t moved = 0;
  for (std::uint32_t i = 0; i < plain.points.size(); ++i) {
    const bool widened = i == 2 || i == 3 || i == 11 || i == 14 || i == r_arm.first + 2 || i == r_arm.first + 3 ||
                         i == l_arm.first + 1 || i == l_arm.first + 4;
    if (widened) {
      moved += grown.points[i] != plain.points[i];
    } else {
      EXPECT_EQ(grown.points[i], plain.points[i]) << "point " << i;
    }
  }
  EXPECT_EQ(moved, 8U);
  // The side profile's right hand: ±(half-width + 3 cm) along u_z (+x here) about the grown centre.
  EXPECT_TRUE(grown.points[r_arm.first + 2].isApprox(hand + Eigen::Vector3d(d.hand_half_width_m + 0.03, 0, 0), 1e-12));
}

TEST(BoundaryCurves, SideProfilesAreOffsetAlongTheChestNormal) {
  const SkeletonFrame f = standing();
  const CurveSet c = curves_of(f);
  const Curve& arm = c.curves[static_cast<std::size_t>(HumanCurve::RArmSide)];
  const double w = default_adult_profile().dimensions.arm_half_width_m;
  EXPECT_TRUE(c.points[arm.first].isApprox(f[Joint::RShoulder].position + Eigen::Vector3d(w, 0, 0), 1e-12));
  EXPECT_TRUE(c.points[arm.first + 5].isApprox(f[Joint::RShoulder].position - Eigen::Vector3d(w, 0, 0), 1e-12));
}

TEST(BoundaryCurves, RigidMotionMovesEveryPointByTheSameMotion) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < test::cmu_walk().frames.size(); i += 40) {
    const SkeletonFrame& f = test::cmu_walk().frames[i];
    const Eigen::Vector3d shift = test::draw3(u, rng);
    const double angle = 3.0 * u(rng);
    const Eigen::Vector3d axis = test::draw3(u, rng).normalized();
    const Eigen::Isometry3d T = Eigen::Translation3d(shift) * Eigen::AngleAxisd(angle, axis);
    SkeletonFrame g = f;
    g.transform(T);
    const CurveSet a = curves_of(f);
    const CurveSet b = curves_of(g);
    for (std::size_t k = 0; k < a.points.size(); ++k) ASSERT_TRUE(b.points[k].isApprox(T * a.points[k], 1e-9)) << i << " " << k;
  }
}

TEST(BoundaryCurves, DegenerateInputStaysFinite) {
  const BodyProfile p = default_adult_profile();
  CurveSet c = make_human_curve_set();
  // Torso points collinear.
  SkeletonFrame collinear = standing();
  collinear.observe(Joint::RHip, {0, 0, 1.0});
  collinear.observe(Joint::LHip, {0, 0, 0.5});
  ASSERT_EQ(build_human_curves(collinear, p, c), CurveStatus::Ok);
  EXPECT_TRUE(c.all_finite());
  // A fully straight arm: the bisector of eq. 21 vanishes.
  SkeletonFrame straight = standing();
  straight.observe(Joint::RElbow, {0, -0.18, 1.2});
  straight.observe(Joint::RWrist, {0, -0.18, 0.9});
  ASSERT_EQ(build_human_curves(straight, p, c), CurveStatus::Ok);
  EXPECT_TRUE(c.all_finite());
  EXPECT_NEAR((bp(c, 2) - straight[Joint::RElbow].position).norm(), p.dimensions.arm_half_width_m, 1e-12);
  // Joints repaired onto their parents: zero directions.
  SkeletonFrame lost = standing();
  for (Joint j : {Joint::RElbow, Joint::RWrist, Joint::LKnee, Joint::LAnkle, Joint::Nose, Joint::REye, Joint::LEye, Joint::REar, Joint::LEar})
    lost.clear(j);
  ASSERT_TRUE(repair(lost, p).ok());
  ASSERT_EQ(build_human_curves(lost, p, c), CurveStatus::Ok);
  EXPECT_TRUE(c.all_finite());
  // Everything on one point.
  SkeletonFrame point;
  for (Joint j : kAllJoints) point.observe(j, {1, 2, 3});
  ASSERT_EQ(build_human_curves(point, p, c), CurveStatus::Ok);
  EXPECT_TRUE(c.all_finite());
}

TEST(BoundaryCurves, MissingOrNonFiniteJointIsRefused) {
  CurveSet c = make_human_curve_set();
  SkeletonFrame f = standing();
  f.clear(Joint::LWrist);
  EXPECT_EQ(build_human_curves(f, default_adult_profile(), c), CurveStatus::NotRepaired);
  SkeletonFrame g = standing();
  g.observe(Joint::LWrist, {std::nan(""), 0, 0});
  EXPECT_EQ(build_human_curves(g, default_adult_profile(), c), CurveStatus::NonFinite);
}

TEST(BoundaryCurves, HeadFrameFallBacksInOrder) {
  const BodyProfile p = default_adult_profile();
  HumanCurveFrames frames;
  CurveSet c = make_human_curve_set();
  SkeletonFrame f = standing();
  f.clear(Joint::REye);
  ASSERT_TRUE(repair(f, p).ok());
  ASSERT_EQ(build_human_curves(f, p, c, &frames), CurveStatus::Ok);
  EXPECT_EQ(frames.head.source, HeadFrameSource::Ears);
  f.clear(Joint::REar);
  f.clear(Joint::REye);
  ASSERT_TRUE(repair(f, p).ok());
  ASSERT_EQ(build_human_curves(f, p, c, &frames), CurveStatus::Ok);
  EXPECT_EQ(frames.head.source, HeadFrameSource::NoseLeftEar);
  SkeletonFrame g = standing();
  for (Joint j : {Joint::REye, Joint::LEye, Joint::REar, Joint::LEar}) g.clear(j);
  ASSERT_TRUE(repair(g, p).ok());
  ASSERT_EQ(build_human_curves(g, p, c, &frames), CurveStatus::Ok);
  EXPECT_EQ(frames.head.source, HeadFrameSource::NeckPoints);
  // With the neck points the head frame's x axis is the torso's left axis.
  EXPECT_TRUE(frames.head.T.linear().col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
}

}  // namespace
}  // namespace sweepwatch
