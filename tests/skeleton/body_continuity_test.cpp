#include "sweepwatch/skeleton/body_continuity.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace sweepwatch {
namespace {

SkeletonFrame at(const SkeletonFrame& f, double t, const Eigen::Vector3d& shift) {
  SkeletonFrame out = f;
  out.timestamp = t;
  for (Joint j : kAllJoints)
    if (out[j].status == JointStatus::Observed) out[j].position += shift;
  return out;
}

TEST(BodyContinuity, TheRealWalkIsOneBodyFrameAfterFrame) {
  // Every frame of the CMU walk at 120 Hz and at every 4th frame (30 Hz): never a jump.
  for (std::size_t step : {1U, 4U}) {
    BodyContinuity c;
    const auto& frames = test::cmu_walk().frames;
    for (std::size_t i = 0; i < frames.size(); i += step) {
      const ContinuityResult r = c.judge(frames[i]);
      EXPECT_TRUE(r.same_body) << "frame " << i << ": " << r.jump_m << " m > " << r.limit_m << " m";
      if (i > 0) {
        EXPECT_EQ(r.compared, kTrunkJoints.size());
      }
      c.remember(frames[i]);
    }
  }
}

TEST(BodyContinuity, ATrunkThatMovesFartherThanAPersonCanIsAnotherBody) {
  // Closed form: 3 m/s × 1/30 s + 0.15 m = 0.25 m allowed in one period.
  const SkeletonFrame& f = test::cmu_walk().frames[0];
  BodyContinuity c;
  c.remember(at(f, 1.0, Eigen::Vector3d::Zero()));
  const double dt = 1.0 / 30.0;
  const ContinuityResult near = c.judge(at(f, 1.0 + dt, Eigen::Vector3d(0.24, 0.0, 0.0)));
  EXPECT_TRUE(near.same_body);
  EXPECT_NEAR(near.limit_m, 0.25, 1e-12);
  const ContinuityResult far = c.judge(at(f, 1.0 + dt, Eigen::Vector3d(0.0, 0.26, 0.0)));
  EXPECT_FALSE(far.same_body);
  EXPECT_NEAR(far.jump_m, 0.26, 1e-12);
  // Half a second later the same 0.26 m is a walk: 3 × 0.5 + 0.15 = 1.65 m allowed.
  EXPECT_TRUE(c.judge(at(f, 1.5, Eigen::Vector3d(0.0, 0.26, 0.0))).same_body);
}

TEST(BodyContinuity, OneWildJointCannotMakeAJump) {
  const SkeletonFrame& f = test::cmu_walk().frames[0];
  BodyContinuity c;
  c.remember(at(f, 1.0, Eigen::Vector3d::Zero()));
  SkeletonFrame wild = at(f, 1.033, Eigen::Vector3d::Zero());
  wild[Joint::RHip].position.x() += 5.0;
  EXPECT_TRUE(c.judge(wild).same_body);  // the other four trunk joints stayed
  // The other person stands 1 m away, but their neck happens to be where this one's was: the
  // smallest displacement decides, so the check errs towards "one body" (a real person's noisy
  // frame never becomes a stop) and finds a swap whenever the whole trunk moved.
  SkeletonFrame other = at(f, 1.033, Eigen::Vector3d(1.0, 0.0, 0.0));
  other[Joint::Neck].position = f[Joint::Neck].position;
  EXPECT_TRUE(c.judge(other).same_body);
  other[Joint::Neck].position.x() += 1.0;
  EXPECT_FALSE(c.judge(other).same_body);
}

TEST(BodyContinuity, AJointHiddenOnTheLastFrameCannotHideASwap) {
  // The right hip was last seen a second ago: against that sighting it could have moved 3.15 m.
  // Only the last accepted frame's joints are compared, so the 2 m jump of the rest is found.
  const SkeletonFrame& f = test::cmu_walk().frames[0];
  BodyContinuity c;
  c.remember(at(f, 0.0, Eigen::Vector3d::Zero()));
  SkeletonFrame hidden = at(f, 1.0, Eigen::Vector3d::Zero());
  hidden[Joint::RHip].status = JointStatus::Missing;
  c.remember(hidden);
  const ContinuityResult r = c.judge(at(f, 1.033, Eigen::Vector3d(2.0, 0.0, 0.0)));
  EXPECT_FALSE(r.same_body);
  EXPECT_EQ(r.compared, kTrunkJoints.size() - 1);
}

TEST(BodyContinuity, OnlyObservedTrunkJointsAreJudgedAndRemembered) {
  const SkeletonFrame& f = test::cmu_walk().frames[0];
  BodyContinuity c;
  EXPECT_EQ(c.judge(f).compared, 0);  // nothing remembered: nothing to judge, one body
  SkeletonFrame seen = at(f, 1.0, Eigen::Vector3d::Zero());
  for (Joint j : kTrunkJoints) seen[j].status = JointStatus::Repaired;  // a carried or repaired trunk
  c.remember(seen);
  const ContinuityResult r = c.judge(at(f, 1.033, Eigen::Vector3d(3.0, 0.0, 0.0)));
  EXPECT_EQ(r.compared, 0);
  EXPECT_TRUE(r.same_body);
  c.remember(at(f, 1.0, Eigen::Vector3d::Zero()));
  c.reset();
  EXPECT_EQ(c.judge(at(f, 1.033, Eigen::Vector3d(3.0, 0.0, 0.0))).compared, 0);
}

}  // namespace
}  // namespace sweepwatch
