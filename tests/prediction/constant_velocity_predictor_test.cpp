#include "sweepwatch/prediction/constant_velocity_predictor.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "test_support.hpp"

// Closed-form cases of the constant-velocity prediction (prediction/constant_velocity_predictor.hpp):
// every expected value is worked out here from the formula in the header, never by the predictor.
namespace sweepwatch {
namespace {

// A real standing pose (the first frame of the CMU walk), moved by d, at time t.
SkeletonFrame pose(double t, const Eigen::Vector3d& d = Eigen::Vector3d::Zero()) {
  SkeletonFrame f = test::cmu_walk().frames.front();
  f.timestamp = t;
  for (JointState& j : f.joints)
    if (j.present()) j.position += d;
  return f;
}

PredictionSettings settings(double shift_s = 0.5) {
  PredictionSettings s;
  s.mode = PredictionMode::ConstantVelocity;
  s.shift_s = shift_s;
  return s;
}

void expect_moved_by(const SkeletonFrame& predicted, const SkeletonFrame& from, const Eigen::Vector3d& d, double tol = 1e-12) {
  for (Joint j : kAllJoints)
    EXPECT_LT((predicted[j].position - from[j].position - d).norm(), tol)
        << joint_name(j) << ": " << (predicted[j].position - from[j].position).transpose() << " instead of " << d.transpose();
}

TEST(ConstantVelocityPredictor, FirstFrameIsHeld) {
  ConstantVelocityPredictor p(settings());
  SkeletonFrame out;
  const SkeletonFrame f = pose(1.0);
  p.predict(f, 1.0, out);
  expect_moved_by(out, f, Eigen::Vector3d::Zero());
}

TEST(ConstantVelocityPredictor, RigidTranslationPredictsXPlusVTimesShift) {
  // 0.8 m/s along x and 0.3 m/s along y (0.854 m/s, under the 1.6 m/s cap), frames 37 ms apart.
  const Eigen::Vector3d v(0.8, 0.3, 0.0);
  const double dt = 0.037;
  ConstantVelocityPredictor p(settings(0.5));
  SkeletonFrame out;
  for (int k = 0; k < 5; ++k) {
    const double t = 2.0 + k * dt;
    const SkeletonFrame f = pose(t, v * (t - 2.0));
    p.predict(f, t, out);
    if (k == 0) continue;
    // A constant raw velocity smooths to itself; every joint moves with the body: x + v·shift.
    expect_moved_by(out, f, v * 0.5, 1e-9);
    for (Joint j : kAllJoints) EXPECT_NEAR((p.velocity(j) - v).norm(), 0.0, 1e-9) << joint_name(j);
  }
}

TEST(ConstantVelocityPredictor, SpeedsAboveTheCapAreCappedAtMaxSpeedTimesShift) {
  // 3 m/s along −y: the body's displacement over 0.5 s is capped at 1.6 m/s · 0.5 s = 0.8 m.
  const Eigen::Vector3d v(0.0, -3.0, 0.0);
  ConstantVelocityPredictor p(settings(0.5));
  SkeletonFrame out;
  p.predict(pose(0.0), 0.0, out);
  const SkeletonFrame f = pose(0.04, v * 0.04);
  p.predict(f, 0.04, out);
  expect_moved_by(out, f, Eigen::Vector3d(0.0, -0.8, 0.0), 1e-9);
  // A lower cap, set by the user: 1.0 m/s · 0.5 s.
  PredictionSettings slow = settings(0.5);
  slow.max_speed_mps = 1.0;
  ConstantVelocityPredictor q(slow);
  q.predict(pose(0.0), 0.0, out);
  q.predict(f, 0.04, out);
  expect_moved_by(out, f, Eigen::Vector3d(0.0, -0.5, 0.0), 1e-9);
}

TEST(ConstantVelocityPredictor, ALimbKeepsItsOwnVelocityForTheLimbHorizonOnly) {
  // The body stands still; the right wrist moves at 1 m/s along z. Shift 0.5 s, limb horizon
  // 0.2 s: the wrist is predicted 0.2 m up, not 0.5 m; every other joint stays.
  PredictionSettings s = settings(0.5);
  s.limb_horizon_s = 0.2;
  ConstantVelocityPredictor p(s);
  SkeletonFrame out;
  SkeletonFrame a = pose(0.0);
  p.predict(a, 0.0, out);
  SkeletonFrame b = pose(0.05);
  b[Joint::RWrist].position += Eigen::Vector3d(0.0, 0.0, 0.05);
  p.predict(b, 0.05, out);
  for (Joint j : kAllJoints) {
    const Eigen::Vector3d expected = j == Joint::RWrist ? Eigen::Vector3d(0.0, 0.0, 0.2) : Eigen::Vector3d::Zero();
    EXPECT_NEAR((out[j].position - b[j].position - expected).norm(), 0.0, 1e-9) << joint_name(j);
  }
  // A shift shorter than the horizon: the limb's own velocity for the whole shift (0.1 s → 0.1 m).
  ConstantVelocityPredictor shorter(settings(0.1));
  shorter.predict(a, 0.0, out);
  shorter.predict(b, 0.05, out);
  EXPECT_NEAR((out[Joint::RWrist].position - b[Joint::RWrist].position - Eigen::Vector3d(0, 0, 0.1)).norm(), 0.0, 1e-9);
}

TEST(ConstantVelocityPredictor, VelocityIsSmoothedWithTheExponentialOfItsTimeConstant) {
  // 0.5 m/s along x for two frames, then 1.5 m/s: v = α·1.5 + (1 − α)·0.5, α = 1 − exp(−dt/τ).
  const double dt = 0.04, tau = 0.1;
  PredictionSettings s = settings(0.5);
  s.velocity_time_constant_s = tau;
  ConstantVelocityPredictor p(s);
  SkeletonFrame out;
  p.predict(pose(0.0), 0.0, out);
  p.predict(pose(dt, {0.5 * dt, 0, 0}), dt, out);
  EXPECT_NEAR(p.velocity(Joint::Neck).x(), 0.5, 1e-12);  // the first difference is taken as it is
  const SkeletonFrame f = pose(2 * dt, {0.5 * dt + 1.5 * dt, 0, 0});
  p.predict(f, 2 * dt, out);
  const double alpha = 1.0 - std::exp(-dt / tau);
  const double v = alpha * 1.5 + (1.0 - alpha) * 0.5;
  for (Joint j : kAllJoints) EXPECT_NEAR(p.velocity(j).x(), v, 1e-9) << joint_name(j);
  expect_moved_by(out, f, Eigen::Vector3d(v * 0.5, 0, 0), 1e-9);
}

TEST(ConstantVelocityPredictor, RepairedJointsGetNoVelocityOfTheirOwn) {
  // The body moves at 0.4 m/s along y. The left wrist is repaired (mapped onto its elbow) in the
  // newest frame, so it jumped by ~0.25 m: that jump is no velocity; it moves with the body.
  const Eigen::Vector3d v(0.0, 0.4, 0.0);
  ConstantVelocityPredictor p(settings(0.5));
  SkeletonFrame out;
  p.predict(pose(0.0), 0.0, out);
  SkeletonFrame b = pose(0.04, v * 0.04);
  b[Joint::LWrist].position = b[Joint::LElbow].position;
  b[Joint::LWrist].status = JointStatus::Repaired;
  b[Joint::LWrist].mapped_to = Joint::LElbow;
  p.predict(b, 0.04, out);
  EXPECT_NEAR((p.velocity(Joint::LWrist) - v).norm(), 0.0, 1e-9);
  EXPECT_NEAR((out[Joint::LWrist].position - b[Joint::LWrist].position - v * 0.5).norm(), 0.0, 1e-9);
  // Seen again: still no velocity of its own until observed in two frames in a row.
  SkeletonFrame c = pose(0.08, v * 0.08);
  p.predict(c, 0.08, out);
  EXPECT_NEAR((out[Joint::LWrist].position - c[Joint::LWrist].position - v * 0.5).norm(), 0.0, 1e-9);
}

TEST(ConstantVelocityPredictor, ATimeThatDoesNotAdvanceHoldsThePose) {
  ConstantVelocityPredictor p(settings());
  SkeletonFrame out;
  p.predict(pose(1.0), 1.0, out);
  const SkeletonFrame same_time = pose(1.0, {0.1, 0, 0});
  p.predict(same_time, 1.0, out);
  expect_moved_by(out, same_time, Eigen::Vector3d::Zero());
  p.reset();
  const SkeletonFrame after_reset = pose(2.0, {0.5, 0, 0});
  p.predict(after_reset, 2.0, out);
  expect_moved_by(out, after_reset, Eigen::Vector3d::Zero());
}

TEST(ConstantVelocityPredictor, RefusesSettingsThatAreNotPositiveAndFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {0.0, -0.5, nan, std::numeric_limits<double>::infinity()}) {
    PredictionSettings s = settings();
    s.shift_s = bad;
    EXPECT_THROW(ConstantVelocityPredictor{s}, std::invalid_argument);
    s = settings();
    s.max_speed_mps = bad;
    EXPECT_THROW(ConstantVelocityPredictor{s}, std::invalid_argument);
    s = settings();
    s.limb_horizon_s = bad;
    EXPECT_THROW(ConstantVelocityPredictor{s}, std::invalid_argument);
    s = settings();
    s.velocity_time_constant_s = bad;
    EXPECT_THROW(ConstantVelocityPredictor{s}, std::invalid_argument);
  }
}

}  // namespace
}  // namespace sweepwatch
